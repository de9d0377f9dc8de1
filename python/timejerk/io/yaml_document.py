"""The one reader of YAML documents (JointTrajectory messages, MoveIt's joint_limits.yaml).

``load_yaml(text, where)`` parses one document with PyYAML's safe loader (no Python objects,
only mappings, lists and scalars) under three caps, each a ``ValueError`` naming ``where``:

- size: at most ``MAX_YAML_BYTES`` characters of text (the readers also cap the file's bytes);
- depth: mappings and lists nest at most ``MAX_YAML_DEPTH`` deep, counted while composing, so a
  ``[[[[...`` bomb is refused before PyYAML's recursive composer or constructor go deep;
- expanded size: at most ``MAX_YAML_NODES`` nodes *counting every alias as the whole subtree
  it stands for*, counted while composing. An alias bomb (anchors nested 9 deep, each a list of
  9 aliases of the previous one) is refused after a few hundred nodes of text instead of
  expanding to 9^9 values in a later walk or repr; an alias of a node that is still being
  composed (``&a {trajectory: *a}``, a cycle) is refused too.

So the work of loading, and of any walk over the result, is bounded by the text's size and
these caps. Multiple documents in one text are an error.
"""

from __future__ import annotations

from typing import Any

import yaml

MAX_YAML_BYTES = 64 * 1024 * 1024  # [characters] a 1e5-point JointTrajectory is ~20 MB
MAX_YAML_DEPTH = 64                # a JointTrajectory needs 5, a wrapped one 7
MAX_YAML_NODES = 8_000_000         # nodes after alias expansion (1e5 points x ~35 nodes)


class _Capped(Exception):
    """A cap was hit (carries the message)."""


class _BoundedLoader(yaml.SafeLoader):
    """SafeLoader that counts nodes (aliases by their subtree's size) and depth while composing."""

    max_depth = MAX_YAML_DEPTH
    max_nodes = MAX_YAML_NODES

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._nodes = 0
        self._depth = 0
        self._sizes: dict[int, int] = {}

    def _count(self, nodes: int) -> None:
        self._nodes += nodes
        if self._nodes > self.max_nodes:
            raise _Capped(f"more than {self.max_nodes} values after expanding aliases "
                          "(an alias bomb?)")

    # The scanner looks ahead over every open flow collection (O(depth^2) for '[' * 5000): its
    # nesting is capped where it grows, before the composer sees a node.
    def fetch_flow_collection_start(self, TokenClass: Any) -> None:
        if self.flow_level >= self.max_depth:
            raise _Capped(f"mappings and lists nest more than {self.max_depth} deep")
        super().fetch_flow_collection_start(TokenClass)

    def add_indent(self, column: int) -> bool:
        if len(self.indents) >= self.max_depth:
            raise _Capped(f"mappings and lists nest more than {self.max_depth} deep")
        return super().add_indent(column)

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            anchor = self.peek_event().anchor
            node = self.anchors.get(anchor)
            if node is not None:
                size = self._sizes.get(id(node))
                if size is None:
                    raise _Capped(f"alias *{anchor[:40]} refers to a value that contains it "
                                  "(a recursive document)")
                self._count(size)
            return super().compose_node(parent, index)
        self._depth += 1
        if self._depth > self.max_depth:
            raise _Capped(f"mappings and lists nest more than {self.max_depth} deep")
        start = self._nodes
        self._count(1)
        node = super().compose_node(parent, index)
        self._sizes[id(node)] = self._nodes - start
        self._depth -= 1
        return node


def load_yaml(text: str, where: str, max_bytes: int = MAX_YAML_BYTES) -> Any:
    """The document of `text` (safe loader, capped: see the module docstring); ValueError
    naming `where` for invalid YAML or a cap hit."""
    if len(text) > max_bytes:
        raise ValueError(f"{where}: {len(text)} characters of YAML, more than the {max_bytes} "
                         "allowed")
    loader = None
    try:
        loader = _BoundedLoader(text)  # checks the characters already
        return loader.get_single_data()
    except _Capped as error:
        raise ValueError(f"{where}: YAML refused: {error}") from None
    except yaml.YAMLError as error:
        raise ValueError(f"{where}: not valid YAML: {_short(error)}") from None
    except (ValueError, TypeError, RecursionError, OverflowError) as error:
        # int() beyond Python's digit limit, an unhashable key PyYAML lets through, ...
        raise ValueError(f"{where}: not valid YAML: {_short(error)}") from None
    finally:
        if loader is not None:
            loader.dispose()


def _short(error: BaseException, limit: int = 300) -> str:
    text = " ".join(str(error).split())
    return text if len(text) <= limit else text[:limit - 3] + "..."
