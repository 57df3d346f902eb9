"""Tests of service/: the runtime, its HTTP API and the live server."""
