"""Grounding models: Single-RNN, J-DRAGGN and I-DRAGGN, their training and model directories."""
