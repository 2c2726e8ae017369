"""What a stage's results depend on beyond its config: the package code it runs.

Snakemake's own code trigger covers only a rule's text, so each rule carries a hash of the
modules its stage runs as a param: its entry module and every modexp module reached from it
by imports. The hash is of the code's syntax tree without docstrings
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


def _imports(tree: ast.AST) -> set[str]:
    """The modexp modules a module imports, anywhere in it (`from . import x`, `from .x import y`)."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            names.update([node.module] if node.module else [alias.name for alias in node.names])
    return names


def code_hash(*modules: str) -> str:
    """The hash of modexp modules by name and every modexp module they import, so a rule
    names only its stage's entry points; cli (its imports not followed: it reaches every
    stage) and io (its output writing) are always included."""
    here = Path(__file__).parent
    sources, todo = {}, ["cli", "io", *modules]
    while todo:
        name = todo.pop()
        if name in sources:
            continue
        sources[name] = (here / f"{name}.py").read_text()
        if name != "cli":
            todo.extend(_imports(ast.parse(sources[name])))
    return source_hash(*(sources[name] for name in sorted(sources)))
