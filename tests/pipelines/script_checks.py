"""What the pipeline-script tests share: a script of pipelines/scripts loaded as a module (its own folder on
the path, as when it runs), and named checks that print ok/FAIL and set the exit status."""
import importlib.util
import os
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
SCRIPTS = os.path.join(ROOT, "pipelines", "scripts")


def load_script(name):
    if SCRIPTS not in sys.path:
        sys.path.insert(0, SCRIPTS)
    spec = importlib.util.spec_from_file_location(name, os.path.join(SCRIPTS, name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


failed = []


def check(name, ok):
    print(("ok   " if ok else "FAIL ") + name)
    if not ok:
        failed.append(name)


def finish():
    if failed:
        print("%d failed" % len(failed))
    sys.exit(1 if failed else 0)
