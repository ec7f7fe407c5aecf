"""Load a hierarchy written as nested YAML; a name listed under two parents is one node with both."""

from __future__ import annotations

from pathlib import Path

import yaml

from tidyplan.errors import InputError
from tidyplan.inputs import parse_yaml, read_text
from tidyplan.naming import check_printable
from tidyplan.preferences.experts.hierarchy import Hierarchy, normalize

TOP_KEYS = ("name", "tree", "synonyms", "extends")


def load_yaml_hierarchy(path: str | Path) -> Hierarchy:
    """A hierarchy from a YAML file `{name, tree, synonyms?}` (see data/hierarchies/*.yaml).

    `tree` nests mappings and lists; every key or list item is a node (mapping keys are categories,
    list items leaves or categories). Raises InputError naming the file and line on bad input.
    """
    path = Path(path)
    return parse_yaml_hierarchy(read_text(path, what="hierarchy"), source=str(path))


def _top(doc, source: str) -> dict:
    """The top-level nodes by key; InputError for a key that is not text or not one of TOP_KEYS."""
    if not isinstance(doc, yaml.MappingNode):
        raise InputError("a hierarchy file must be a mapping with 'name' and 'tree'", path=source, line=1)
    top = {}
    for k, v in doc.value:
        if not isinstance(k, yaml.ScalarNode) or k.value not in TOP_KEYS:
            shown = k.value if isinstance(k, yaml.ScalarNode) else "a non-text key"
            raise InputError(f"unknown top-level key {shown!r} (a hierarchy has {', '.join(TOP_KEYS)})",
                             path=source, line=k.start_mark.line + 1)
        top[k.value] = v
    if "tree" not in top:
        raise InputError("missing key 'tree'", path=source, line=1)
    return top


def parse_yaml_hierarchy(text: str, source: str = "<string>") -> Hierarchy:
    """Like `load_yaml_hierarchy` but from text; `source` names it in errors."""
    top = _top(parse_yaml(text, path=source).root, source)
    name_node = top.get("name")
    name = name_node.value if isinstance(name_node, yaml.ScalarNode) else Path(source).stem

    labels: list[str] = []
    parents: list[list[int]] = []
    ids: dict[str, int] = {}

    def node_id(label_node: yaml.Node, parent: int | None) -> int:
        if not isinstance(label_node, yaml.ScalarNode) or not str(label_node.value).strip():
            raise InputError("a node name must be a non-empty string", path=source,
                             line=label_node.start_mark.line + 1)
        try:
            check_printable(str(label_node.value), what="node name")
        except InputError as exc:
            raise InputError(str(exc), path=source, line=label_node.start_mark.line + 1) from None
        key = normalize(str(label_node.value))
        if key not in ids:
            ids[key] = len(labels)
            labels.append(key)
            parents.append([])
        i = ids[key]
        if parent is not None and parent not in parents[i] and parent != i:
            parents[i].append(parent)
        return i

    def walk(node: yaml.Node, parent: int | None) -> None:
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                i = node_id(k, parent)
                walk(v, i)
        elif isinstance(node, yaml.SequenceNode):
            for item in node.value:
                if isinstance(item, yaml.MappingNode):
                    walk(item, parent)
                else:
                    node_id(item, parent)
        elif isinstance(node, yaml.ScalarNode):
            if node.tag != "tag:yaml.org,2002:null":
                node_id(node, parent)
        else:
            raise InputError("unexpected YAML node in tree", path=source, line=node.start_mark.line + 1)

    syn_nodes: list = []
    ext = top.get("extends")
    if ext is not None:
        # `extends: other.yaml` (beside this file): that tree's nodes first, then this file's additions
        if not isinstance(ext, yaml.ScalarNode):
            raise InputError("'extends' must name one YAML file", path=source, line=ext.start_mark.line + 1)
        folder = Path(source).parent.resolve()
        base_path = (folder / str(ext.value)).resolve()
        if base_path.parent != folder or base_path.suffix not in (".yaml", ".yml"):
            raise InputError(f"'extends' must name a .yaml file in the same folder, not {ext.value!r}",
                             path=source, line=ext.start_mark.line + 1)
        if base_path == Path(source).resolve():
            raise InputError("a hierarchy cannot extend itself", path=source, line=ext.start_mark.line + 1)
        base_top = _top(parse_yaml(read_text(base_path, what="hierarchy it extends"), path=str(base_path)).root,
                        str(base_path))
        if "extends" in base_top:
            raise InputError("the hierarchy it extends extends another; only one level is supported",
                             path=str(base_path), line=base_top["extends"].start_mark.line + 1)
        walk(base_top["tree"], None)
        syn_nodes.append((base_top.get("synonyms"), str(base_path)))
    walk(top["tree"], None)
    syn_nodes.append((top.get("synonyms"), source))
    synonyms: dict[int, list[str]] = {}
    for syn_node, where in syn_nodes:
        if syn_node is None:
            continue
        if not isinstance(syn_node, yaml.MappingNode):
            raise InputError("'synonyms' must map a node name to a list of names", path=where,
                             line=syn_node.start_mark.line + 1)
        for k, v in syn_node.value:
            key = normalize(str(k.value))
            if key not in ids:
                raise InputError(f"synonyms for {k.value!r}, which is not a node of the tree", path=where,
                                 line=k.start_mark.line + 1)
            items = v.value if isinstance(v, yaml.SequenceNode) else [v]
            names = [str(x.value) for x in items if isinstance(x, yaml.ScalarNode)]
            try:
                for n in names:
                    check_printable(n, what="synonym")
            except InputError as exc:
                raise InputError(str(exc), path=where, line=k.start_mark.line + 1) from None
            synonyms.setdefault(ids[key], []).extend(names)
    try:
        return Hierarchy.build(name, labels, parents, synonyms, source=source)
    except InputError as exc:
        raise InputError(str(exc), path=source) from None
