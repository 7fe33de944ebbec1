"""The ``agility`` command line. Each ``*_cmd`` module registers one subcommand."""
