import sys

from .core.build import main

sys.exit(main())
