"""Placeholder."""
PARTS = []
