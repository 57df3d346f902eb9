"""Data in: annotation formats, trusted images, the real clusters; no other export code."""
