"""How the problem is approximated: the paper's GA and sparse A* (see README.md here)."""
