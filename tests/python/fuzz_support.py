"""The text mutator of the fuzz tests, written once: test_fuzz.py mutates the example task
files with it, test_fuzz_readers.py the CSV, JointTrajectory YAML, joint_limits.yaml and bag
metadata; each passes its own odd numbers and odd text."""

import re

from hypothesis import strategies as st

NUMBER = re.compile(r"-?\d+(\.\d+)?(e-?\d+)?")


@st.composite
def mutated_text(draw, text: str, odd_numbers: list[str], odd_text: list[str]) -> str:
    """`text` after 1 to 4 edits drawn by hypothesis, each one of: a number (NUMBER) replaced
    by one of odd_numbers, 1 to 40 characters deleted, one of odd_text or up to 8 random
    characters inserted, two lines swapped (and one of them repeated). An empty text takes the
    edits that need no characters."""
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["number", "delete", "insert", "line"]))
        if kind == "number":
            spans = [m.span() for m in NUMBER.finditer(text)] or [(0, 0)]
            a, b = draw(st.sampled_from(spans))
            text = text[:a] + draw(st.sampled_from(odd_numbers)) + text[b:]
        elif kind == "delete" and text:
            a = draw(st.integers(0, len(text) - 1))
            text = text[:a] + text[a + draw(st.integers(1, 40)):]
        elif kind == "insert":
            a = draw(st.integers(0, len(text)))
            text = text[:a] + draw(st.one_of(st.sampled_from(odd_text),
                                             st.text(max_size=8))) + text[a:]
        else:
            lines = text.splitlines(keepends=True) or [""]
            i, j = draw(st.integers(0, len(lines) - 1)), draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
            if draw(st.booleans()):
                lines.insert(i, lines[j])
            text = "".join(lines)
    return text
