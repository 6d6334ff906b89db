"""Bundled aircraft files, installed as the package data ``aerotrim.bundled``."""
