"""Language: the label schema, data readers, tokenisation and the synthetic corpus."""
