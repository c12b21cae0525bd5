"""Evaluation: route monitoring and scoring, records, the batch runner and
summaries."""
