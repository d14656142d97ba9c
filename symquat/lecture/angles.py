"""Printed forms of the part «angles» of the lecture (see symquat.lecture): none transcribed yet."""
