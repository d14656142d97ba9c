"""Printed forms of the part «definition» of the lecture (see symquat.lecture): none transcribed yet."""
