"""Comparing a render with its reference: error metrics, FLIP, and Mitsuba's Z-test.

``compare_images(test, ref, ref_var)`` returns a dict of metrics and a pass/fail verdict
against :data:`THRESHOLDS` (the only place thresholds are written).

Metrics (RGB unless named ``*_Y``; Y is :func:`raytrace.colour.luminance`):

* ``mae``, ``rmse``, ``psnr``, ``max_error`` from OpenImageIO's ``ImageBufAlgo.compare``
  (PSNR relative to peak 1, as OIIO defines it);
* ``rel_mse`` = mean((t - r)^2 / (r^2 + 1e-2)), the usual relative MSE;
* ``mae_Y``, ``rmse_Y``, ``rel_mse_Y`` on luminance;
* ``flip`` mean HDR-FLIP (``flip_evaluator.evaluate(reference, test, "HDR")``), with its
  per-pixel map under ``maps["flip"]``;
* ``ztest_*``: the render-test criterion of Mitsuba 3 (src/render/tests/test_renders.py):
  the per-sample variance of the reference is floored at 1e-4 (their handling of
  near-zero variance), ``z = |t - r| * sqrt(test_spp / var)``, two-sided p-value,
  significance ``alpha = 0.01`` with the Sidak correction ``1 - (1 - alpha)^(1/pixels)``,
  and the image passes when at least 99.75 % of the (pixel, channel) tests pass
  (their count over the three channels, divided by 3).  Mitsuba compares in XYZ; we
  compare our linear RGB channels.  Our stored variance is the variance *of the
  reference mean*; times the reference spp it is the per-sample variance Mitsuba uses.
"""

from __future__ import annotations

import math

import numpy as np

#: Every threshold of the validation, with the measurement behind it.
#:
#: Measured on scenes/whitted.toml at 160x160 (reference: llvm_ad_rgb, 1024 spp in 8
#: batches; ours at ``test_spp``), mean HDR-FLIP / relative MSE / Z-test pass fraction:
#:   correct render            0.0092 / 1.5e-4 / 100 %    (at 4 spp: 0.029 / 1.8e-3)
#:   Phong exponent halved     0.0139 / 5.1e-3 / 99.13 %  (mirror only: 0.0118 / 1.1e-3 / 99.32 %)
#:   glass IOR + 0.05          0.0290 / 3.1e-3 / 99.46 %
#:   point light moved 5 %     0.0657 / 1.3e-3 / 83.65 %
#: scenes/cornell.toml (160x160, same settings): correct 0.0050 / 5.7e-5 / 100 %;
#:   all Phong exponents halved 0.0145 / 2.9e-3 / 98.5 %; point light moved 5 % 0.160 /
#:   2.4e-2 / 32 %.  The other five scenes: FLIP 0.0018-0.0034, rel. MSE <= 2.4e-5.
#: (A faint highlight alone, k_s = 0.15 on the Cornell block, is below any threshold.)
#: So ``max_flip`` and ``max_rel_mse`` sit about 2x and 3x above the correct render and
#: below every control; the Z-test parameters are Mitsuba's own.  Renders are compared
#: at ``test_spp`` (at 4 spp our own edge noise alone gives FLIP 0.029).
THRESHOLDS = {
    "max_flip": 0.02,  # mean HDR-FLIP above this fails
    "max_rel_mse": 5e-4,  # relative MSE above this fails
    "z_alpha": 0.01,  # Mitsuba: significance level before the Sidak correction
    "z_pass_fraction": 0.9975,  # Mitsuba: fraction of pixel tests that must pass
    "z_var_floor": 1e-4,  # Mitsuba: floor on the reference's per-sample variance
    "test_spp": 64,  # our samples per pixel when validating against a reference
}


def _oiio_compare(test: np.ndarray, ref: np.ndarray) -> dict:
    import OpenImageIO as oiio

    a = oiio.ImageBuf(np.ascontiguousarray(test, np.float32))
    b = oiio.ImageBuf(np.ascontiguousarray(ref, np.float32))
    c = oiio.ImageBufAlgo.compare(a, b, 1e30, 1e30)
    psnr = float(c.PSNR)
    return {
        "mae": float(c.meanerror),
        "rmse": float(c.rms_error),
        "psnr": psnr if math.isfinite(psnr) else float("inf"),
        "max_error": float(c.maxerror),
    }


#: Below this largest value an image is black here.  HDR-FLIP picks its exposures from
#: the reference's luminance and aborts the process (a C++ exception, "Start exposure must
#: be smaller than stop exposure!") when there is none, and already when its largest value
#: is about 2^-30 (1e-9: a scene of dim lights, sweep 13); :func:`flip` therefore scales
#: dim pairs first (:data:`FLIP_DIM`).
FLIP_BLACK = 1e-20

#: A pair whose scale (the reference's largest value, else the test's) is below this is
#: multiplied by the power of two that brings it to [0.5, 1) before HDR-FLIP.  HDR-FLIP
#: is invariant under such a scale (its exposures move by the same power of two): the
#: mean moved by at most 3e-8 for scales of 2^-10 and 2^-20 (measured, flip-evaluator).
FLIP_DIM = 2.0**-8


def flip(test: np.ndarray, ref: np.ndarray) -> tuple[float, np.ndarray]:
    """Mean HDR-FLIP and the (H, W) error map (reference first, as FLIP expects).  A black
    reference (nothing above ``FLIP_BLACK``) takes its exposures from the test image (the
    error is then what the test's light looks like against black), and two black images
    differ by 0; a dim pair is scaled first (:data:`FLIP_DIM`)."""
    import flip_evaluator

    r = np.maximum(np.asarray(ref, np.float64), 0.0)
    t = np.maximum(np.asarray(test, np.float64), 0.0)
    top = r.max(initial=0.0)
    black = not top > FLIP_BLACK  # (decided before any scale: sweep 15's 1e-21 against
    if black:  # 1e-3 was lifted above FLIP_BLACK by the test's scale, and aborted)
        top = t.max(initial=0.0)
        if not top > FLIP_BLACK:
            return 0.0, np.zeros(r.shape[:2], np.float32)
    if top < FLIP_DIM:  # (see FLIP_DIM: else FLIP aborts the process on dim images)
        scale = 2.0 ** -math.floor(math.log2(top))
        r, t = r * scale, t * scale
    big = float(np.finfo(np.float32).max)
    r = np.ascontiguousarray(np.minimum(r, big), np.float32)
    t = np.ascontiguousarray(np.minimum(t, big), np.float32)
    kw = {}
    if black:
        _, _, got = flip_evaluator.evaluate(t, t, "HDR", applyMagma=False)
        kw["parameters"] = {k: got[k] for k in ("startExposure", "stopExposure", "numExposures")}
    emap, mean, _params = flip_evaluator.evaluate(r, t, "HDR", applyMagma=False, **kw)
    emap = np.asarray(emap, np.float32)
    if emap.ndim == 3:
        emap = emap[..., 0]
    return float(mean), emap


def _norm_sf2(z: np.ndarray) -> np.ndarray:
    """Two-sided p-value 2 (1 - Phi(z)) = erfc(z / sqrt 2)."""
    from math import erfc

    return np.vectorize(lambda x: erfc(x / math.sqrt(2.0)), otypes=[np.float64])(z)


def z_test(
    test: np.ndarray,
    ref: np.ndarray,
    ref_sample_var: np.ndarray,
    test_spp: int,
    alpha: float | None = None,
    pass_fraction: float | None = None,
) -> dict:
    """Mitsuba's render-test Z-test (see the module docstring)."""
    alpha = THRESHOLDS["z_alpha"] if alpha is None else alpha
    pass_fraction = THRESHOLDS["z_pass_fraction"] if pass_fraction is None else pass_fraction
    var = np.maximum(np.asarray(ref_sample_var, np.float64), THRESHOLDS["z_var_floor"])
    z = np.abs(np.asarray(test, np.float64) - ref) * np.sqrt(test_spp / var)
    p = _norm_sf2(z)
    pixels = test.shape[0] * test.shape[1]
    sidak = 1.0 - (1.0 - alpha) ** (1.0 / pixels)
    ok = p > sidak
    frac = np.count_nonzero(ok) / 3.0 / pixels
    return {
        "ztest_pass": bool(frac >= pass_fraction),
        "ztest_fraction": float(frac),
        "ztest_alpha": float(sidak),
        "ztest_min_p": float(p.min()),
        "ztest_failed_pixels": int(np.count_nonzero(~ok.all(axis=2))),
        "_ok": ok,
    }


def compare_images(
    test,
    ref,
    ref_var=None,
    test_spp: int | None = None,
    ref_spp: int | None = None,
    max_flip: float | None = None,
) -> dict:
    """Metrics of ``test`` (H, W, 3) against ``ref`` (H, W, 3).

    ``ref_var`` is the per-pixel variance of the reference mean (our ``NAME.var.exr``),
    ``ref_spp`` the reference's sample count and ``test_spp`` ours; with all three the
    Z-test runs.  Returns plain numbers under their names, ``passed`` (bool),
    ``failures`` (list of str) and ``maps`` ({"flip": (H, W), "ztest_ok": (H, W) bool}).
    """
    from ..colour import luminance

    test = np.nan_to_num(np.asarray(test, np.float32)[..., :3])
    ref = np.nan_to_num(np.asarray(ref, np.float32)[..., :3])
    if test.shape != ref.shape:
        from ..errors import UserError

        raise UserError(
            f"image sizes differ: test {test.shape[1]}x{test.shape[0]}, "
            f"reference {ref.shape[1]}x{ref.shape[0]}"
        )
    max_flip = THRESHOLDS["max_flip"] if max_flip is None else float(max_flip)
    out = _oiio_compare(test, ref)
    d = test.astype(np.float64) - ref
    out["rel_mse"] = float(np.mean(d * d / (ref.astype(np.float64) ** 2 + 1e-2)))
    ty, ry = luminance(test), luminance(ref)
    dy = ty - ry
    out["mae_Y"] = float(np.mean(np.abs(dy)))
    out["rmse_Y"] = float(np.sqrt(np.mean(dy * dy)))
    out["rel_mse_Y"] = float(np.mean(dy * dy / (ry * ry + 1e-2)))
    out["flip"], fmap = flip(test, ref)
    out["mean_ref_Y"] = float(np.mean(ry))
    maps = {"flip": fmap}
    failures = []
    if out["flip"] > max_flip:
        failures.append(f"mean HDR-FLIP {out['flip']:.4f} > {max_flip}")
    if out["rel_mse"] > THRESHOLDS["max_rel_mse"]:
        failures.append(f"relative MSE {out['rel_mse']:.2e} > {THRESHOLDS['max_rel_mse']:.0e}")
    if ref_var is not None and test_spp and ref_spp:
        zt = z_test(test, ref, np.asarray(ref_var, np.float64)[..., :3] * ref_spp, test_spp)
        maps["ztest_ok"] = zt.pop("_ok").all(axis=2)
        out.update(zt)
        if not zt["ztest_pass"]:
            failures.append(
                f"Z-test: {100 * zt['ztest_fraction']:.2f} % of pixel tests pass "
                f"< {100 * THRESHOLDS['z_pass_fraction']:.2f} %"
            )
    else:
        out["ztest_pass"] = None
        out["ztest_skipped"] = (
            "no variance image of the reference" if ref_var is None
            else "no sample count of the reference (its sidecar)" if not ref_spp
            else "no sample count of the test (--spp)"
        )  # fmt: skip
    out["max_flip"] = max_flip
    out["passed"] = not failures
    out["failures"] = failures
    out["maps"] = maps
    return out


def json_metrics(m: dict) -> dict:
    """The metrics without the maps (for :func:`raytrace.files.json_text`, which writes
    the PSNR of identical images, +inf, as null)."""
    return {k: v for k, v in m.items() if k != "maps"}


def read_linear(path, what: str = "image") -> np.ndarray:
    """The R, G, B channels of an EXR of linear radiance, as (H, W, 3) float32.

    Raises UserError (naming ``path``) for anything else a comparison would silently get
    wrong: a display-encoded format (PNG, JPEG: 8-bit sRGB, not radiance), or pixels that
    are NaN or infinite (a metric over them is meaningless).  ``what`` names the role
    ("test", "reference") in the message.
    """
    from pathlib import Path

    from ..errors import UserError
    from ..film import image_info, read_rgb

    path = Path(path)
    if path.suffix.lower() != ".exr":
        raise UserError(
            f"{path}: expected an OpenEXR file of linear radiance as the {what} "
            f"({path.suffix or 'no suffix'} images are display-encoded, not radiance)"
        )
    info = image_info(path) if path.is_file() else ("openexr",)  # (read_rgb says what is missing)
    if info is not None and info[0] != "openexr":
        raise UserError(
            f"{path}: expected an OpenEXR file of linear radiance as the {what}, but it is a "
            f"{info[0].upper()} image (display-encoded, not radiance) named .exr"
        )
    rgb = read_rgb(path)
    bad = int(np.count_nonzero(~np.isfinite(rgb).all(axis=2)))
    if bad:
        raise UserError(f"{path}: {bad} pixels of the {what} are NaN or infinite")
    return rgb


def check_same_size(test_path, test: np.ndarray, ref_path, ref: np.ndarray) -> None:
    """UserError naming both files when the images differ in size."""
    from ..errors import UserError

    if test.shape[:2] != ref.shape[:2]:
        th, tw = test.shape[:2]
        rh, rw = ref.shape[:2]
        raise UserError(
            f"{test_path}: the test image is {tw}x{th} but the reference {ref_path} is "
            f"{rw}x{rh}; render at the reference's size (--width {rw} --height {rh})"
        )


def read_variance(var_path, ref_path, ref: np.ndarray) -> np.ndarray | None:
    """The reference's per-pixel variance image at ``var_path`` (NAME.var.exr beside the
    reference ``ref_path``, whose pixels ``ref`` are), read as :func:`read_linear` reads;
    None where there is none; UserError naming both files where its size differs from
    the reference's (the Z-test failed on a numpy broadcast, with a traceback)."""
    from pathlib import Path

    from ..errors import UserError

    if not Path(var_path).is_file():
        return None
    var = read_linear(var_path, "reference's variance")
    if np.any(var < 0):  # (a variance is a mean of squares: sweep 17 fed -1 to the Z-test)
        raise UserError(
            f"{var_path}: the reference's variance has {int(np.sum(var < 0))} negative "
            "values; render the reference again (raytrace reference --force)"
        )
    if var.shape != ref.shape:
        raise UserError(
            f"{var_path}: the reference's variance is {var.shape[1]}x{var.shape[0]} but the "
            f"reference {ref_path} is {ref.shape[1]}x{ref.shape[0]}; render the reference "
            "again (raytrace reference --force)"
        )
    return var
