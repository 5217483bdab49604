"""Measured indexer accuracy: test-rig data (chapter 9) and its error analysis (chapter 10)."""
