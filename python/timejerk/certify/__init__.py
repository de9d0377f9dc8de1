"""Certificates: the trajectory check, the controller model and the servoj stream."""
