"""The routers, one per group of routes, and the answers built from the domain objects."""
