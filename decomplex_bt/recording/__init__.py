"""Recording runs: the event sink the other stages write to, and MCAP files."""
