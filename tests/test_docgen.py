"""hmv-gym docs --check: a generated doc is stale when an input changed and edited when its output did."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from hmv_gym import docgen


def _made(root: Path, outputs: dict[str, str]) -> None:
    (root / "docs").mkdir(exist_ok=True)
    inputs = {"src/law.py": docgen.file_digest(root / "src/law.py")}
    entry = {"commands": [list(c) for c in docgen.by_name(["baselines"])[0].commands], "commit": "abc", "made": "",
             "minutes": 0.0, "inputs": inputs, "outputs": outputs}  # fmt: skip
    (root / docgen.MANIFEST).write_text(json.dumps({"baselines": entry}))


def test_a_changed_input_makes_its_doc_stale_and_names_the_file(tmp_path: Path) -> None:
    (tmp_path / "src").mkdir()
    (tmp_path / "src/law.py").write_text("K = 2.0\n")
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs/out.md").write_text("# out\n")
    _made(tmp_path, {"docs/out.md": docgen.file_digest(tmp_path / "docs/out.md")})
    docs = docgen.by_name(["baselines"])
    assert docgen.stale(tmp_path, docs) == {}
    (tmp_path / "src/law.py").write_text("K = 2.1\n")
    assert docgen.stale(tmp_path, docs) == {"baselines": ["input src/law.py changed"]}
    (tmp_path / "src/law.py").unlink()
    assert docgen.stale(tmp_path, docs) == {"baselines": ["input src/law.py is gone"]}


def test_an_edited_output_or_section_is_named(tmp_path: Path) -> None:
    (tmp_path / "src").mkdir()
    (tmp_path / "src/law.py").write_text("K = 2.0\n")
    readme = tmp_path / "README.md"
    readme.write_text("# t\n\nhand\n\n## Gen\n\nmade\n\n## Hand\n\nhand\n")
    docgen.replace_section(readme, "## Gen", "## Gen\n\nmade again\n")
    assert readme.read_text() == "# t\n\nhand\n\n## Gen\n\nmade again\n\n## Hand\n\nhand\n"
    section = docgen.section_text(readme, "## Gen")
    assert section == "## Gen\n\nmade again\n"
    _made(tmp_path, {"README.md::## Gen": docgen._digest(section.encode())})
    docs = docgen.by_name(["baselines"])
    readme.write_text(readme.read_text().replace("## Hand\n\nhand", "## Hand\n\nedited by hand"))
    assert docgen.stale(tmp_path, docs) == {}  # the hand-written part is not the generator's
    readme.write_text(readme.read_text().replace("made again", "edited"))
    assert docgen.stale(tmp_path, docs) == {"baselines": ["output README.md::## Gen was edited after it was made"]}


def test_a_section_goes_before_a_given_heading_when_absent(tmp_path: Path) -> None:
    page = tmp_path / "p.md"
    page.write_text("# p\n\n## Use\n\nuse\n")
    docgen.replace_section(page, "## Table", "## Table\n\nrows\n", before="## Use\n")
    assert page.read_text() == "# p\n\n## Table\n\nrows\n\n## Use\n\nuse\n"


def test_never_made_and_unknown_docs(tmp_path: Path) -> None:
    assert docgen.stale(tmp_path, docgen.by_name(["oracle"])) == {"oracle": ["never made by hmv-gym docs"]}
    with pytest.raises(ValueError, match=r"unknown doc\(s\) \['oracel'\]; expected names from"):
        docgen.by_name(["oracel"])


def test_no_doc_reads_what_a_later_doc_writes() -> None:
    """In the committed manifest, every doc's inputs written by another doc come from one made before it."""
    root = docgen.checkout_root()
    manifest = docgen.load_manifest(root)
    order = [d.name for d in docgen.DOCS]
    writer = {out.partition("::")[0]: name for name, e in manifest.items() for out in e["outputs"]}
    late = [
        (name, path, writer[path])
        for name, e in manifest.items() for path in e["inputs"]
        if path in writer and writer[path] != name and order.index(writer[path]) > order.index(name)
    ]  # fmt: skip
    assert late == []
