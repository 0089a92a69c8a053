"""The ``draggn`` command line."""
