"""The quick tier (``-m "not slow"``) stays what the README says: over half of the tests, its
list of slow tests naming tests that exist (issue 44, item 7). Its time, 52 s for 937 tests on
2 cores on 2026-12-24, is measured, not tested: a test cannot time the tier it is part of."""

from __future__ import annotations

import ast

import pytest

from ..conftest import TESTS
from ..quick_tier import SLOW_TESTS, is_slow


def test_every_slow_test_named_exists():
    # a renamed test would leave the list naming nothing and the test itself in the quick tier
    defined = set()
    for path in TESTS.rglob("test_*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        defined |= {
            f"{path.stem}::{node.name}"
            for node in tree.body
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test_")
        }
    assert SLOW_TESTS - defined == set()


def test_the_quick_tier_is_over_half_of_the_tests(request):
    items = request.session.items
    if len({item.module.__name__ for item in items}) < len(list(TESTS.rglob("test_*.py"))):
        pytest.skip("the whole suite is not collected (a file or a selection was asked for)")
    quick = [item for item in items if not is_slow(item)]
    assert len(quick) > len(items) / 2, (len(quick), len(items))
