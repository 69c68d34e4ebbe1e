"""docs/course.md is what docs/make_course.py writes: the same commands, each a valid
command line, every picture present."""

import importlib.util
import re

from conftest import ROOT

from raytrace.cli import build_parser


def _script():
    spec = importlib.util.spec_from_file_location("make_course", ROOT / "docs" / "make_course.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_page_and_script_agree_and_every_command_parses():
    mod = _script()
    text = (ROOT / "docs" / "course.md").read_text()
    blocks = re.findall(r"^```\n(raytrace [^\n]*)\n```$", text, flags=re.M)
    assert blocks == mod.commands()
    parser = build_parser()
    for cmd in blocks:
        argv = cmd.split()
        assert argv[0] == "raytrace"
        args = parser.parse_args(argv[1:])  # argparse exits on an invalid command line
        assert args.scene and (ROOT / args.scene).is_file()
    pics = re.findall(r"!\[[^\]]*\]\(course/([^)]+)\)", text)
    assert len(pics) >= 20
    for p in pics:
        assert (ROOT / "docs" / "course" / p).is_file(), p
    wanted = [p for _, _, steps in mod.SECTIONS for _, _, ps in steps for p in ps]
    assert pics == wanted
    # the page without the quoted output is the script's page without it
    page = mod.page({})
    strip = re.compile(r"```text\n(?:.*?\n)?```\n\n", flags=re.S)
    assert strip.sub("", text) == strip.sub("", page)
