"""The predictor: text + world to grounded, planned and executed behaviour."""
