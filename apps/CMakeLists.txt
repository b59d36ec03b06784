# the phasecast command (being written)
