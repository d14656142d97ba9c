"""Printed forms of the part «rotation» of the lecture (see symquat.lecture): none transcribed yet."""
