"""Prints, relative to PREFIX, the folder where this interpreter finds packages installed under
PREFIX: the one on sys.path (Debian: lib/python3.X/dist-packages), else lib/python3.X/site-packages.
Relative, so that `cmake --install --prefix DIR` puts the package under DIR."""
import os
import sys

prefix = sys.argv[1]
version = f"python{sys.version_info[0]}.{sys.version_info[1]}"
relative = [os.path.join("lib", version, d) for d in ("dist-packages", "site-packages")]
print(next((r for r in relative if os.path.join(prefix, r) in sys.path), relative[1]))
