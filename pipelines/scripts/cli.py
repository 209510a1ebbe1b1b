"""The pipeline scripts' entry point: a missing or unreadable input (or an output that cannot be written)
ends the script with one line naming the file and the reason, exit status 2, instead of a traceback."""
import os
import sys


def run(main):
    prog = os.path.basename(sys.argv[0])
    try:
        return main()
    except OSError as e:
        print("%s: %s: %s" % (prog, e.filename if e.filename is not None else "(no file)", e.strerror or e), file=sys.stderr)
        return 2
