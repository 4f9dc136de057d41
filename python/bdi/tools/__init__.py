"""Tools for rule authors: ``check`` (the consistency checker), ``explain`` (why a robot
selected what it did), ``space`` (the admissible percepts of an agent), ``generate`` (random
stratified agents), ``percepts`` (percept files), and ``reference`` (the Prolog reference
semantics and the differential comparison against the engine)."""
