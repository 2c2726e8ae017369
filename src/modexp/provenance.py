"""What a stage's results depend on beyond its config: the package code it runs.

Snakemake's own code trigger covers only a rule's text, so each rule carries a hash of the
modules its stage runs as a param. The hash is of the code's syntax tree without docstrings
(comments are not in the tree), so editing the prose does not rerun a study of many hours.
"""

from __future__ import annotations

import ast
import hashlib
from pathlib import Path


def _without_docstrings(tree: ast.AST) -> ast.AST:
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                node.body = body[1:] or [ast.Pass()]
    return tree


def source_hash(*sources: str) -> str:
    digest = hashlib.sha256()
    for source in sources:
        digest.update(ast.dump(_without_docstrings(ast.parse(source))).encode())
    return digest.hexdigest()[:16]


def code_hash(*modules: str) -> str:
    """The hash of modexp modules by name; cli is always included, every stage runs through it."""
    here = Path(__file__).parent
    return source_hash(*((here / f"{name}.py").read_text() for name in ("cli",) + modules))
