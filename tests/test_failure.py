import pytest

from modexp import failure


def test_paper_counts():
    assert len(failure.failure_sets(9, [0, 1, 2, 3])) == 130  # Quadropod
    assert len(failure.failure_sets(14, [0, 1, 2, 3])) == 470  # Lizard


def test_names_are_stable_and_round_trip():
    names = failure.failure_sets(14, [0, 1, 3])
    assert names[0] == "none"
    assert names[1] == "0"
    assert "3-7-12" in names
    assert len(set(names)) == len(names)
    for text in names:
        assert failure.parse(text, 14).name == text
    assert failure.parse("3-7-12", 14).joints == (3, 7, 12)
    assert failure.level("3-7-12") == 3 and failure.level("none") == 0


@pytest.mark.parametrize("bad", ["7-3", "3-3", "14", "x", "", "-1"])
def test_non_canonical_names_are_refused(bad):
    with pytest.raises(ValueError):
        failure.parse(bad, 14)


def test_sample_is_seeded_and_keeps_every_level():
    a = failure.failure_sets(14, [0, 1, 2, 3], sample=2, seed=5)
    assert a == failure.failure_sets(14, [0, 1, 2, 3], sample=2, seed=5)
    assert [failure.level(n) for n in a] == [0, 1, 1, 2, 2, 3, 3]
    assert a != failure.failure_sets(14, [0, 1, 2, 3], sample=2, seed=6)


def test_a_sample_per_level_keeps_the_small_levels_whole():
    """config/evidence.yaml: every level-0 and level-1 set, 8 seeded sets at levels 2 and 3."""
    sets = failure.failure_sets(14, [0, 1, 2, 3], sample=[None, None, 8, 8], seed=2015)
    levels = [failure.level(n) for n in sets]
    assert [levels.count(i) for i in range(4)] == [1, 14, 8, 8]
    same_draw = failure.failure_sets(14, [2, 3], sample=8, seed=2015)  # the same seeded draw per level
    assert sets[15:] == same_draw
