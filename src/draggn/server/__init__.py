"""The HTTP API and web page served by ``draggn serve`` (needs the ``web`` extra)."""
