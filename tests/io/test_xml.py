"""The hardened XML layer: caps, entity handling, malformed input, exact positions, element paths."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from robokin.errors import ParseError
from robokin.io.xml import element_path, parse_xml

MULTILINE = (
    '<?xml version="1.0"?>\n'                       # 1
    "<robot name='r'>\n"                            # 2
    "  <!-- <link name='commented'/> -->\n"         # 3
    "\t<link name=\"a\"\n"                          # 4  tab: column 2
    "        other='x > y'>\n"                      # 5  '>' inside an attribute value
    "    <visual><geometry><box size='1 1 1'/></geometry></visual>\n"   # 6
    "    <![CDATA[ <not_an_element/> ]]>\n"         # 7
    "  </link><?pi <fake/> ?>  <joint\n"            # 8
    "     name='j' type='fixed'><parent link='a'/>\n"   # 9
    "     <child link='b'/></joint>\n"              # 10
    "</robot>\n"
)


def _positions(doc):
    return {element_path(el): pos for el, pos in doc.positions.items()}


def test_every_start_tag_has_its_exact_line_and_column():
    doc = parse_xml(MULTILINE, "m.urdf")
    assert doc.exact_columns
    assert _positions(doc) == {
        "": (2, 1),
        "link[@name='a']": (4, 2),
        "link[@name='a']/visual": (6, 5),
        "link[@name='a']/visual/geometry": (6, 13),
        "link[@name='a']/visual/geometry/box": (6, 23),
        "joint[@name='j']": (8, 27),
        "joint[@name='j']/parent": (9, 28),
        "joint[@name='j']/child": (10, 6),
    }


def test_columns_count_characters_not_bytes():
    doc = parse_xml("<robot name='é'><link name='ü'/>  <link name='ß'/></robot>".encode())
    assert sorted(doc.positions.values()) == [(1, 1), (1, 17), (1, 35)]


def test_element_path_names_and_positions_unnamed_siblings():
    doc = parse_xml("<robot><link name=\"it's\"><visual/><visual/><collision/></link></robot>")
    paths = [element_path(el) for el in doc.root.iter()]
    assert paths == ["", "link[@name=\"it's\"]", "link[@name=\"it's\"]/visual",
                     "link[@name=\"it's\"]/visual[2]", "link[@name=\"it's\"]/collision"]


def test_malformed_xml_reports_lxml_line_and_column():
    text = "<robot>\n  <link name='a'>\n  </lnk>\n</robot>\n"
    with pytest.raises(ParseError) as info:
        parse_xml(text, "bad.urdf")
    err = info.value
    assert (err.path, err.line, err.column) == ("bad.urdf", 3, 9)
    assert "mismatch" in err.reason
    assert str(err).startswith("bad.urdf:3:9: malformed XML")


def test_unclosed_attribute_quote_is_a_parse_error_with_line():
    with pytest.raises(ParseError) as info:
        parse_xml("<robot>\n<link name='a/>\n</robot>", "q.urdf")
    assert info.value.line is not None and info.value.line >= 2


def test_empty_file_is_a_clear_error():
    with pytest.raises(ParseError, match="empty file"):
        parse_xml(b"", "e.urdf")
    with pytest.raises(ParseError, match="empty file"):
        parse_xml(b"  \n\t ", "e.urdf")


def test_binary_garbage_is_a_clear_error():
    with pytest.raises(ParseError, match="binary data"):
        parse_xml(bytes(range(256)) * 4, "g.urdf")
    with pytest.raises(ParseError, match="does not start with '<'"):
        parse_xml(b"\x89PNG\r\n\x1a\n garbage", "g.urdf")


def test_xxe_probe_reads_nothing(tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("TOP-SECRET-CONTENT")
    text = (f'<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY x SYSTEM "file://{secret}">]>\n'
            "<robot name='r'><link name='a'>&x;</link></robot>")
    doc = parse_xml(text, "x.urdf")
    from lxml import etree
    assert "TOP-SECRET" not in etree.tostring(doc.root, encoding="unicode")
    assert doc.doctype is not None and doc.entities == ("x",)


def test_xxe_in_attribute_is_refused_without_reading():
    text = '<!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]><robot name="&x;"/>'
    with pytest.raises(ParseError, match="external entity"):
        parse_xml(text)


def test_entity_bomb_fails_fast():
    decls = '<!ENTITY a0 "lol">' + "".join(
        f'<!ENTITY a{i} "{f"&a{i - 1};" * 10}">' for i in range(1, 12))
    text = f'<?xml version="1.0"?><!DOCTYPE r [{decls}]><robot name="&a11;"><link>&a11;</link></robot>'
    with pytest.raises(ParseError, match="amplification"):  # how fast: benchmarks/limits.py
        parse_xml(text)


def test_size_cap_rejects_before_parsing():
    data = b"<robot>" + b" " * (33 * 1024 * 1024) + b"</robot>"
    with pytest.raises(ParseError, match="over the 33,554,432-byte limit"):  # how fast: benchmarks/limits.py
        parse_xml(data)


def test_depth_cap():
    deep = "<robot>" + "<a>" * 70 + "</a>" * 70 + "</robot>"
    with pytest.raises(ParseError, match="deeper than 64"):
        parse_xml(deep)
    ok = "<robot>" + "<a>" * 62 + "</a>" * 62 + "</robot>"
    assert parse_xml(ok).root.tag == "robot"


def test_element_count_cap():
    text = "<robot>" + "<a/>" * 50 + "</robot>"
    with pytest.raises(ParseError, match="51 elements"):
        parse_xml(text, max_elements=50)


def test_declared_encoding_is_honoured():
    text = "<?xml version='1.0' encoding='ISO-8859-1'?>\n<robot name='caf\u00e9'><link/></robot>"
    doc = parse_xml(text.encode("latin-1"))
    assert doc.root.get("name") == "café"
    assert doc.position(doc.root[0]) == (2, 20)
    # and text with such a declaration is accepted too
    assert parse_xml(text).root.get("name") == "café"


def test_positions_stay_exact_after_a_tricky_doctype():
    text = ('<?xml version="1.0"?>\n<!DOCTYPE robot [\n  <!ENTITY gt2 "a > b">\n'
            '  <!-- a comment with <robot> and > -->\n  <!ENTITY q \'"<quoted>"\'>\n]>\n'
            '<robot name="r">\n   <link name="a"/></robot>')
    doc = parse_xml(text)
    assert doc.exact_columns and doc.entities == ("gt2", "q")
    assert sorted(doc.positions.values()) == [(7, 1), (8, 4)]
    assert doc.doctype.startswith("<!DOCTYPE robot [") and doc.doctype.endswith("]>")


def test_importing_robokin_io_does_not_import_lxml():
    import subprocess
    import sys

    code = "import sys, robokin.io; print('lxml' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_falls_back_to_lxml_lines_when_the_scan_disagrees(monkeypatch):
    import robokin.io.xml as xml_module

    monkeypatch.setattr(xml_module, "scan_start_tags", lambda text: ([], None, False))
    doc = parse_xml("<robot>\n  <link\n   name='a'/>\n</robot>")
    assert not doc.exact_columns
    assert sorted(doc.positions.values()) == [(1, 1), (3, 1)]  # lxml's line is where the tag ends


# --- what TinyXML2 reads and libxml2 refuses: tolerated and noted ---------------------------------

def test_a_version_0_0_declaration_is_tolerated_and_noted_positions_unchanged():
    text = '<?xml version="0.0" ?>\n<robot name="r">\n  <link name="a"/>\n</robot>\n'
    doc = parse_xml(text.encode(), "v.urdf")
    assert [(n.kind, n.line, n.column) for n in doc.notes] == [("xml-version", 1, 1)]
    assert "'0.0'" in doc.notes[0].message
    assert sorted(doc.positions.values()) == [(2, 1), (3, 3)] and doc.exact_columns
    assert doc.text == text  # the text is the file's, declaration included


def test_blank_text_or_a_comment_before_the_declaration_is_tolerated():
    for prefix, lines in (("\n", 1), ("   ", 0), ("<!-- generated -->\n", 1)):
        doc = parse_xml((prefix + '<?xml version="1.0"?>\n<robot name="r"/>').encode())
        assert [n.kind for n in doc.notes] == ["xml-declaration-position"], prefix
        assert doc.notes[0].line == 1 + lines
        assert doc.position(doc.root) == (2 + lines, 1)


def test_a_tolerated_declaration_keeps_its_encoding():
    raw = '\n<?xml version="1.0" encoding="ISO-8859-1"?>\n<robot name="\u00e9"/>'.encode("latin-1")
    doc = parse_xml(raw)
    assert doc.root.get("name") == "\u00e9" and [n.kind for n in doc.notes] == ["xml-declaration-position"]


def test_a_declaration_without_version_is_noted():
    doc = parse_xml(b'<?xml encoding="utf-8"?><robot name="r"/>')
    assert [n.kind for n in doc.notes] == ["xml-version"] and "no version" in doc.notes[0].message


def test_a_good_declaration_and_a_later_pi_are_left_alone():
    doc = parse_xml(b'<?xml version="1.0"?>\n<?xml-stylesheet href="a"?><robot name="r"/>')
    assert doc.notes == []


def test_undeclared_prefixes_are_kept_and_noted_once_per_prefix():
    text = ('<robot name="r">\n  <link name="a"><collision>\n    <drake:proximity_properties>'
            '<drake:mu_static value="1"/></drake:proximity_properties></collision></link>\n'
            '  <joint name="j" type="fixed"><limit sim:k="2" drake:acceleration="3"/></joint>\n</robot>')
    doc = parse_xml(text, "n.urdf")
    tags = [el.tag for el in doc.root.iter() if isinstance(el.tag, str)]
    assert "drake:proximity_properties" in tags and "drake:mu_static" in tags
    limit = doc.root.find("joint/limit")
    assert dict(limit.attrib) == {"sim:k": "2", "drake:acceleration": "3"}
    notes = {n.subject: n for n in doc.notes}
    assert set(notes) == {"drake", "sim"} and all(n.kind == "namespace" for n in doc.notes)
    assert (notes["drake"].line, notes["drake"].column) == (3, 5)  # its first use
    assert "3 uses" in notes["drake"].message and 'xmlns:drake="http://drake.mit.edu"' in notes["drake"].message
    assert doc.exact_columns  # prefixed names still pair with the scanned start tags


def test_namespace_errors_never_excuse_malformed_xml():
    with pytest.raises(ParseError) as info:
        parse_xml("<robot name='r'>\n<drake:a>\n</robot>", "m.urdf")
    assert info.value.kind == "malformed" and info.value.line == 3


@pytest.mark.parametrize("data, kind", [
    (b"", "empty"), (b"<robot>\x00</robot>", "binary"), (b"hello", "not-xml"),
    (b"<robot><a></robot>", "malformed"), (b"<robot>&undeclared;</robot>", "entity"),
    (b'<!DOCTYPE r [<!ENTITY x SYSTEM "file:///etc/passwd">]><robot name="&x;"/>', "entity"),
    (b"<robot>" + b"<a>" * 300 + b"</a>" * 300 + b"</robot>", "limit"),   # libxml2's own depth limit
    (b"<robot>" + b"<a>" * 100 + b"</a>" * 100 + b"</robot>", "depth"),   # robokin's
])
def test_parse_errors_carry_their_kind(data, kind):
    with pytest.raises(ParseError) as info:
        parse_xml(data)
    assert info.value.kind == kind, info.value


def test_the_size_cap_has_its_kind():
    with pytest.raises(ParseError) as info:
        parse_xml(b"<robot/>" + b" " * 100, max_bytes=50)
    assert info.value.kind == "size"


# --- the DOCTYPE: found by a linear scan (issue 7, section 3) -----------------------------------

HOSTILE = Path(__file__).resolve().parents[1] / "checks" / "hostile"
_GUARD = "import sys, time; from robokin.io.xml import parse_xml; t = time.perf_counter(); " \
         "d = parse_xml(open(sys.argv[1], 'rb').read()); " \
         "print(repr(d.doctype)); print(d.internal_subset); print(time.perf_counter() - t)"


@pytest.mark.parametrize("path", sorted(HOSTILE.glob("doctype_*.urdf")), ids=lambda p: p.name)
def test_doctype_payloads_end_quickly_and_the_doctype_is_still_reported(path):
    """The backtracking DOCTYPE regex took 2^n steps on n comments then an apostrophe; run in a
    child process with a generous guard so that a regression fails instead of hanging the suite."""
    text = path.read_text()
    expected = text[text.index("<!DOCTYPE"):text.index("]>\n<robot") + 2]
    out = subprocess.run([sys.executable, "-c", _GUARD, str(path)], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    doctype, subset, seconds = out.stdout.splitlines()
    assert eval(doctype) == expected and subset == "True"  # noqa: S307 - repr of a str we printed


def test_a_bare_doctype_has_no_internal_subset():
    doc = parse_xml('<!DOCTYPE robot SYSTEM "robot[1].dtd"><robot name="r"/>')
    assert doc.doctype == '<!DOCTYPE robot SYSTEM "robot[1].dtd">' and not doc.internal_subset
    assert doc.entities == ()
