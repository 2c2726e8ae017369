from modexp.provenance import code_hash, source_hash

CODE = '''"""Module prose."""

def f(x):
    """Why f."""
    return x + 1  # a comment


class C:
    """Only prose."""
'''


def test_prose_edits_keep_the_hash():
    edited = CODE.replace("Module prose.", "Other prose.").replace("Why f.", "Why not.").replace("a comment", "")
    assert source_hash(edited) == source_hash(CODE)
    assert source_hash(CODE.replace('"""Why f."""', "")) == source_hash(CODE)


def test_code_edits_change_the_hash():
    assert source_hash(CODE.replace("x + 1", "x + 2")) != source_hash(CODE)
    assert source_hash(CODE.replace("class C", "class D")) != source_hash(CODE)


def test_stages_hash_the_modules_they_run():
    assert code_hash("rrt_mp") != code_hash("pso")
    assert code_hash("rrt_mp", "pso") == code_hash("rrt_mp", "pso")


def test_a_stage_hash_follows_the_modules_its_entry_point_imports():
    # evaluation imports rrt_mp, which imports primitive: naming the entry point is enough
    assert code_hash("evaluation") == code_hash("evaluation", "rrt_mp", "primitive", "simulation")
    assert code_hash("evaluation") != code_hash("primitive")
