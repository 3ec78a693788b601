"""``python -m runtime``: the command line (runtime/cli.py; one subcommand per paper)."""
import sys

from .cli import main

sys.exit(main())
