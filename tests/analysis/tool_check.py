"""What the self-tests of the Python tools in tools/analysis share: the tool's path, the tool
loaded as a module, and check(), which prints each result and remembers the failures.

  from tool_check import Checks, tool_path, load_tool
"""
import importlib.util
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def tool_path(name):
    return os.path.join(ROOT, "tools", "analysis", name + ".py")


def load_tool(name):
    sys.path.insert(0, os.path.dirname(tool_path(name)))  # the tools' shared tool_io
    spec = importlib.util.spec_from_file_location(name, tool_path(name))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class Checks:
    def __init__(self):
        self.failures = []

    def __call__(self, cond, what):
        print("%s %s" % ("ok  " if cond else "FAIL", what))
        if not cond:
            self.failures.append(what)

    def exit(self):
        print("%d failure(s)" % len(self.failures))
        sys.exit(1 if self.failures else 0)
