"""Prints the folder under PREFIX where this interpreter finds installed packages: the one on
sys.path (Debian: PREFIX/lib/python3.X/dist-packages), else PREFIX/lib/python3.X/site-packages."""
import os
import sys

prefix = sys.argv[1]
version = f"python{sys.version_info[0]}.{sys.version_info[1]}"
candidates = [os.path.join(prefix, "lib", version, d) for d in ("dist-packages", "site-packages")]
print(next((c for c in candidates if c in sys.path), candidates[1]))
