"""Domain, ranking, harvest steps, use cases, stores: no HTTP; of the runtime, image code."""
