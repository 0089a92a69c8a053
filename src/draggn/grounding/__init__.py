"""The Grounding Module: lifted goals plus the current world to grounded goals."""
