"""Example channel maps and a script that writes example foreign inputs to try them on."""
