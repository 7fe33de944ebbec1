"""The graph's nodes: flight dynamics, maneuver script, live metric nodes, recorder, player."""

