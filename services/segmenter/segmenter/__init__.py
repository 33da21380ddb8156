import ovalgrasp  # noqa: F401  first: its math-library thread defaults must precede numpy's load
