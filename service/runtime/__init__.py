"""Images, preprocessing, model card, backends, lanes, Ranker: no HTTP; core types only."""
