"""One module per element family (disc, ligament, facet, muscle): its spec model and its force law."""
