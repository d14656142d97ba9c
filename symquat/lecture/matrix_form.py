"""Printed forms of the part «matrix_form» of the lecture (see symquat.lecture): none transcribed yet."""
