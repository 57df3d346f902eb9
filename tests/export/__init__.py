"""Tests of export/: the generator, datasets, training, export and evaluation."""
