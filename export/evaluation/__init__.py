"""Ranking metrics, picking heuristics, the fitted feature baseline; no other export code."""
