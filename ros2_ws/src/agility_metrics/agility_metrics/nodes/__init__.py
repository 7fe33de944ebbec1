"""The agility_metrics nodes: live metric nodes, the recorder and the player."""

