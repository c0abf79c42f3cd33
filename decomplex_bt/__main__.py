"""``python -m decomplex_bt`` runs the command line."""

import sys

from decomplex_bt.cli import main

sys.exit(main())
