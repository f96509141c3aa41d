"""Spec schema (Pydantic v2) and loader: YAML files with units and provenance -> validated, SI-converted spec."""
