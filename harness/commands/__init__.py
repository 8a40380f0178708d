"""One module per ``futurex-sumo`` subcommand: ``NAME``, ``HELP``, ``add_arguments(parser)`` and ``main(args)``."""
