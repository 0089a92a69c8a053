"""draggn: command a robot in plain English (DRAGGN, Karamcheti et al. 2017)."""

__version__ = "0.1.0"
