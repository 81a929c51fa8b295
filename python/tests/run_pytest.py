"""CTest's python_* tests: pytest on one test file with the interpreter the module was built for.
Exit 77 (CTest SKIP_RETURN_CODE) with a message when that interpreter has no pytest."""
import sys

try:
    import pytest
except ImportError:
    print("SKIP: pytest is not importable by %s (the Python the module was built for): install it there, "
          "or build with Debian's python3 (-DPython_EXECUTABLE=/usr/bin/python3; scripts/deps.sh installs "
          "python3-pytest and python3-numpy)" % sys.executable)
    sys.exit(77)
sys.exit(pytest.main(["-q", "-p", "no:cacheprovider"] + sys.argv[1:]))
