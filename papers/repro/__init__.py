"""The pieces of papers/reproduce.py: its settings (constants), the runs, the
tables and the report."""
