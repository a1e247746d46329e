"""python -m ancat ARGS...: the ancat command line, in-process (same as the program)."""
import sys

from . import ConfigError, IoError, NumericalError, cli

try:
    sys.exit(cli(*sys.argv[1:]))
except (ConfigError, IoError) as error:
    print(f"ancat: {error}", file=sys.stderr)
    sys.exit(2)
except NumericalError as error:
    print(f"ancat: numerical failure: {error}", file=sys.stderr)
    sys.exit(1)
except ValueError as error:  # usage
    print(f"ancat: {error}", file=sys.stderr)
    sys.exit(2)
