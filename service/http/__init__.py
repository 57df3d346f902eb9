"""The HTTP edge (app, routers, middleware, server, schemas): over core, runtime and config."""
