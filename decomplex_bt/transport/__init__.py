"""Zenoh: the key space the robot and its clients share, and how sessions are opened."""
