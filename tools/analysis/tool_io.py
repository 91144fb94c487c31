"""What the analysis tools share: an error that stops the tool (exit 2, the pipeline's code for
bad input) and a text file written whole or not at all (a temporary file renamed into place).

  from tool_io import die, write_atomic
"""
import os
import sys


def die(msg):
    """Print "<tool>: msg" to stderr and exit with code 2."""
    print(f"{os.path.basename(sys.argv[0])}: {msg}", file=sys.stderr)
    sys.exit(2)


def write_atomic(path, text):
    """Write text to path through path.tmp, so that a reader never sees half a file."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
