"""Printed forms of the part «matrices» of the lecture (see symquat.lecture): none transcribed yet."""
