"""DEV STUB (not committed): placeholder until branch foundation is merged."""
