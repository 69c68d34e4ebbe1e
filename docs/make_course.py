"""Write docs/course.md and its pictures (docs/course/*.png) from the commands they show.

    python docs/make_course.py            # everything: runs every command (a few minutes)
    python docs/make_course.py --text     # docs/course.md only, from the commands' text

Each section of the walk through the course notes is a list of steps; a step is one
``raytrace`` command line exactly as the page prints it.  The script runs each one (in
this process, through :func:`raytrace.cli.main`), keeps what it prints (the first lines,
for the page) and the pictures it writes, and writes the page, so the pictures and the
quoted output are those of the commands shown.  tests/test_course_doc.py checks that the
page and this script agree and that every command on the page is a valid command line.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

PICS = "docs/course"
SIZE = ["--width", "320", "--height", "240"]

#: (title, text, [(command, lines of output quoted, pictures)]); the command's paths are
#: relative to the repository root; OUT/ is a scratch folder whose PNGs are kept.
SECTIONS = [
    (
        "3-D transformations",
        "Each object's `transform` is a list of steps applied in the order written "
        "(translate, scale, rotate about a principal axis, rotate about any axis through a "
        "point, reflect in a plane, shear). `explain --matrices` prints each step's 4×4 and "
        "the running product.",
        [
            ("raytrace explain scenes/transforms.toml --matrices --object 2", 24, []),
            (
                "raytrace render scenes/transforms.toml -o OUT/transforms.png " + " ".join(SIZE),
                0,
                ["transforms.png"],
            ),  # fmt: skip
        ],
    ),
    (
        "Projections",
        "Parallel (orthographic; oblique cavalier, α = 45°, and cabinet, tan α = 2) and "
        "perspective projections of one scene. For a perspective camera `explain "
        "--matrices` also finds the vanishing points of the principal axes: one, two or "
        "three of them.",
        [
            (
                f"raytrace render scenes/projections-{p}.toml -o OUT/projection-{p}.png "
                + " ".join(SIZE),
                0,
                [f"projection-{p}.png"],
            )  # fmt: skip
            for p in ("orthographic", "cavalier", "cabinet", "perspective")
        ]
        + [
            ("raytrace explain scenes/projections-perspective.toml --matrices --object 0", 40, [])
        ],  # fmt: skip
    ),
    (
        "Visible surfaces",
        "The raster engine projects and scan-converts the same triangles the tracer "
        "intersects. `--visibility zbuffer` keeps the nearest fragment by the notes' "
        "incremental depth; `--aov zbuffer` writes that depth buffer (the projected depth, "
        "nearer brighter). `--visibility painter` sorts the polygons instead, with the "
        "four tests, swaps and splits, and `explain --painter` logs which test decided "
        "each pair.",
        [
            (
                "raytrace render scenes/shading.toml --engine raster --aov zbuffer "
                "-o OUT/zbuffer.exr " + " ".join(SIZE),
                0,
                ["zbuffer.zbuffer.png"],
            ),  # fmt: skip
            (
                "raytrace render scenes/shading.toml --engine raster --visibility painter "
                "-o OUT/painter.png " + " ".join(SIZE),
                0,
                ["painter.png"],
            ),  # fmt: skip
            (
                "raytrace explain scenes/shading.toml --painter --limit 14 --width 160 "
                "--height 120",
                24,
                [],
            ),  # fmt: skip
        ],
    ),
    (
        "Curves and surfaces",
        "Bézier and B-spline curves and their basis functions: `explain --curves` draws "
        "each curved object's control polygon (or net), the curve, the points where its "
        "knots fall and the basis functions with the knots marked. The tubes below are "
        "swept along B-splines of orders 2, 3 and 4 over one control polygon.",
        [
            (
                "raytrace explain scenes/curves.toml --curves OUT/curves.png",
                3,
                ["curves_0_order_2.png", "curves_1_order_3.png", "curves_2_order_4.png"],
            ),  # fmt: skip
            (
                "raytrace render scenes/curves.toml -o OUT/curves-render.png " + " ".join(SIZE),
                0,
                ["curves-render.png"],
            ),  # fmt: skip
        ],
    ),
    (
        "Illumination and shading",
        "Flat, Gouraud and Phong shading of one low-polygon sphere (Gouraud evaluates the "
        "model at the vertices and interpolates; Phong interpolates the normals). The "
        'notes\' own model, `[render] model = "classic"`, with `k_d` and `k_s` as written '
        "and a light attenuated by `1 / (a0 + a1 d + a2 d²)`, is `scenes/classic.toml`.",
        [
            (
                "raytrace render scenes/shading.toml -o OUT/shading.png " + " ".join(SIZE),
                0,
                ["shading.png"],
            ),  # fmt: skip
            (
                "raytrace render scenes/classic.toml -o OUT/classic.png " + " ".join(SIZE),
                0,
                ["classic.png"],
            ),  # fmt: skip
        ],
    ),
    (
        "The ray tree",
        "Whitted's tracer follows mirror and refraction rays from every hit, with a shadow "
        "ray to each light. `explain --pixel` prints the tree of one pixel's ray: every "
        "ray's hit, weight and contribution, the shadow rays, and why each branch stopped; "
        "`--tree` and `--side` draw it.",
        [
            (
                "raytrace render scenes/whitted.toml -o OUT/whitted.png " + " ".join(SIZE),
                0,
                ["whitted.png"],
            ),  # fmt: skip
            (
                "raytrace explain scenes/whitted.toml --pixel 166 102 "
                + " ".join(SIZE)
                + " --tree OUT/tree.png --side OUT/side.png",
                30,
                ["tree.png", "side.png"],
            ),  # fmt: skip
        ],
    ),
    (
        "Colour models",
        "`--channels` adds the image in YIQ, HSV or CMY as EXR channels and writes a "
        "picture of each channel: hue as its saturated colour, S, V and Y as grey, I and Q "
        "as the colour they add to grey, C, M and Y as the tint of that ink.",
        [
            (
                "raytrace render scenes/whitted.toml -o OUT/colour.exr --channels hsv "
                "--channels yiq --channels cmy " + " ".join(SIZE),
                0,
                [
                    f"colour.{m}.{c}.png"
                    for m, cs in (("hsv", "HSV"), ("yiq", "YIQ"), ("cmy", "CMY"))
                    for c in cs
                ],
            ),  # fmt: skip
        ],
    ),
]


def commands() -> list[str]:
    """Every command line on the page, in order."""
    return [cmd for _, _, steps in SECTIONS for cmd, _, _ in steps]


def _run(cmd: str, out: Path) -> str:
    from raytrace.cli import main

    argv = cmd.replace("OUT/", f"{out}/").split()[1:]
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(io.StringIO()):
        rc = main(argv + (["-q"] if argv[0] == "render" else []))
    if rc != 0:
        raise SystemExit(f"{cmd}: exit status {rc}")
    return buf.getvalue()


def page(outputs: dict) -> str:
    """docs/course.md from the commands' printed text (command -> text)."""
    lines = [
        "# The course in the renderer",
        "",
        "The topics of the course notes (docs/course-notes.md) in their order, each with the "
        "command that shows it and what that command prints or draws. Written by "
        "`python docs/make_course.py`, which runs every command below: the pictures and the "
        "quoted output are theirs (images at 320 × 240; OUT/ stands for a scratch folder).",
        "",
    ]
    for k, (title, text, steps) in enumerate(SECTIONS, 1):
        lines += [f"## {k}. {title}", "", text, ""]
        for cmd, quote, pics in steps:
            lines += ["```", cmd, "```", ""]
            if quote and cmd in outputs:
                got = outputs.get(cmd, "").rstrip().splitlines()
                shown = got[:quote]
                if len(got) > quote:
                    shown.append(f"... ({len(got) - quote} more lines)")
                lines += ["```text", *shown, "```", ""]
            if pics:
                lines += [" ".join(f"![{p}](course/{p})" for p in pics), ""]
    return "\n".join(lines).rstrip() + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--text", action="store_true", help="only the page (runs the text commands)")
    a = ap.parse_args()
    pics = ROOT / PICS
    pics.mkdir(parents=True, exist_ok=True)
    outputs = {}
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        for _, _, steps in SECTIONS:
            for cmd, quote, names in steps:
                if a.text and not quote:
                    continue
                print(cmd, flush=True)
                outputs[cmd] = _run(cmd, out).replace(str(out), "OUT")
                if a.text:
                    continue
                for n in names:
                    shutil.copyfile(out / n, pics / n)
    (ROOT / "docs" / "course.md").write_text(page(outputs))


if __name__ == "__main__":
    main()
