"""The library under the CLI: one function per job over a validated spec."""
