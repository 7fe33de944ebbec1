"""The node graph from the agility_metrics side: QoS (re-exported from the one registry in
agility_sim.nodes.qos), metric message conversions, and the launcher."""
