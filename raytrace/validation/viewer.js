/* raytrace validation report viewer.  Inlined into index.html by
   raytrace/validation/report_page.py; needs no server and no network (opens from file://).

   Each scene's linear HDR data (ours, Mitsuba's mean and its variance per RGB channel, the
   HDR-FLIP map: half floats, one plane after another, the low bytes of every value then the
   high bytes, zlib-compressed, base64; then one byte per pixel: Python's Z-test verdict) is
   in the JSON block #rt-data.  Display: v * 2^EV, clamp to [0, 1], the sRGB transfer
   (IEC 61966-2-1, as raytrace.colour.linear_to_srgb), rounded to 8 bits. */
(function () {
  "use strict";
  const DATA = JSON.parse(document.getElementById("rt-data").textContent);

  // ------------------------------------------------------------------ decoding
  const HALF = new Float32Array(65536);
  for (let h = 0; h < 65536; h++) {
    const s = h & 0x8000 ? -1 : 1, e = (h >> 10) & 31, f = h & 1023;
    HALF[h] = e === 0 ? s * f * 2 ** -24 : e === 31 ? (f ? NaN : s * Infinity)
      : s * (1 + f / 1024) * 2 ** (e - 15);
  }
  function hexBytes(hex) {
    const out = new Uint8Array(hex.length / 2);
    for (let i = 0; i < out.length; i++) out[i] = parseInt(hex.substr(2 * i, 2), 16);
    return out;
  }
  const LUT = { flip: hexBytes(DATA.luts.magma), rel: hexBytes(DATA.luts.diverging) };
  const LUMA = DATA.luma;

  async function inflate(b64) {
    const bin = atob(b64), u8 = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) u8[i] = bin.charCodeAt(i);
    const stream = new Blob([u8]).stream().pipeThrough(new DecompressionStream("deflate"));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }

  function srgb(c) {
    return c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055;
  }
  /** The 8-bit sRGB code of linear value v (NaN -> 0): the page's display formula. */
  function displayByte(v) {
    if (!(v > 0)) return 0;
    return v >= 1 ? 255 : Math.round(255 * srgb(v));
  }

  const fmt = (v) => (Number.isFinite(v) ? Number(v).toPrecision(4) : String(v));
  const short = (v) => String(Number(Number(v).toPrecision(3)));
  const el = (root, sel) => root.querySelector(sel);
  const VIEWS = ["ours", "ref", "err"];
  const VIEW_NAME = { ours: "ours", ref: "Mitsuba 3", err: "error map" };
  const ERR_NAME = { flip: "HDR-FLIP", rel: "relative error (Y)", z: "Z-test" };
  const MAX_CSS = { single: 640, side: 400 };

  // ------------------------------------------------------------------ one scene
  class Viewer {
    constructor(section, meta) {
      this.sec = section;
      this.m = meta;
      this.W = meta.w;
      this.H = meta.h;
      this.N = meta.w * meta.h;
      this.view = "ours";
      this.prev = "ref";
      this.side = false;
      this.ev = 0;
      this.errmap = "flip";
      this.scale = "auto";
      this.ready = false;
      this.canvas = {};
      this.src = {};
      for (const v of VIEWS) {
        this.canvas[v] = el(section, `canvas[data-pane=${v}]`);
        const c = document.createElement("canvas");
        c.width = this.W;
        c.height = this.H;
        this.src[v] = c;
      }
      this.viewerEl = el(section, ".viewer");
      this.readout = el(section, ".readout");
      this.evInput = el(section, "input[data-ctl=ev]");
      this.evOut = el(section, "output[data-ctl=ev]");
      this.bar = el(section, ".colourbar");
      this.bind();
    }

    async load() {
      const b = await inflate(this.m.data);
      const N = this.N, P = 10, lo = 0, hi = P * N;
      if (b.length !== 2 * P * N + N) throw new Error(`${this.m.name}: data size ${b.length}`);
      const planes = [];
      for (let p = 0; p < P; p++) {
        const a = new Float32Array(N), o = p * N;
        for (let i = 0; i < N; i++) a[i] = HALF[b[lo + o + i] | (b[hi + o + i] << 8)];
        planes.push(a);
      }
      this.ours = planes.slice(0, 3);
      this.ref = planes.slice(3, 6);
      this.var = planes.slice(6, 9);
      this.flip = planes[9];
      this.zok = b.subarray(2 * P * N);
      this.rel = new Float32Array(N);
      for (let i = 0; i < N; i++) {
        let yt = 0, yr = 0;
        for (let c = 0; c < 3; c++) {
          yt += LUMA[c] * this.ours[c][i];
          yr += LUMA[c] * this.ref[c][i];
        }
        this.rel[i] = (yt - yr) / Math.sqrt(yr * yr + 1e-2);
      }
      this.ready = true;
      this.layout();
      this.reset();
      this.paintImage("ours");
      this.paintImage("ref");
      this.paintError();
      this.draw();
      this.updateControls();
      this.sec.dataset.ready = "1";
    }

    // -------------------------------------------------------------- painting
    paintImage(v) {
      const k = Math.pow(2, this.ev), P = v === "ours" ? this.ours : this.ref;
      const ctx = this.src[v].getContext("2d"), img = ctx.createImageData(this.W, this.H);
      const d = img.data;
      for (let i = 0; i < this.N; i++) {
        d[4 * i] = displayByte(P[0][i] * k);
        d[4 * i + 1] = displayByte(P[1][i] * k);
        d[4 * i + 2] = displayByte(P[2][i] * k);
        d[4 * i + 3] = 255;
      }
      ctx.putImageData(img, 0, 0);
    }

    scaleValue() {
      const s = this.m.scales[this.errmap];
      return this.scale === "auto" ? s.auto : s.full;
    }

    paintError() {
      const ctx = this.src.err.getContext("2d"), img = ctx.createImageData(this.W, this.H);
      const d = img.data, N = this.N;
      if (this.errmap === "z") {
        const k = Math.pow(2, this.ev);
        for (let i = 0; i < N; i++) {
          if (this.zok[i]) {
            let y = 0;
            for (let c = 0; c < 3; c++) y += LUMA[c] * this.ref[c][i];
            const g = Math.round(0.55 * displayByte(y * k));
            d[4 * i] = d[4 * i + 1] = d[4 * i + 2] = g;
          } else {
            d[4 * i] = 255; d[4 * i + 1] = 32; d[4 * i + 2] = 160;
          }
          d[4 * i + 3] = 255;
        }
      } else {
        const s = this.scaleValue(), lut = LUT[this.errmap], signed = this.errmap === "rel";
        const src = signed ? this.rel : this.flip;
        for (let i = 0; i < N; i++) {
          let t = src[i] / s;
          t = signed ? (t + 1) / 2 : t;
          const j = 3 * Math.round(255 * Math.min(1, Math.max(0, t || 0)));
          d[4 * i] = lut[j]; d[4 * i + 1] = lut[j + 1]; d[4 * i + 2] = lut[j + 2];
          d[4 * i + 3] = 255;
        }
      }
      ctx.putImageData(img, 0, 0);
      this.paintBar();
    }

    paintBar() {
      const bar = this.bar, c = el(bar, "canvas"), ctx = c.getContext("2d");
      const ticks = bar.querySelectorAll(".ticks span"), title = el(bar, ".cb-title");
      const legend = el(bar, ".zlegend"), barBox = el(bar, ".bar");
      if (this.errmap === "z") {
        barBox.hidden = true;
        legend.hidden = false;
        const lim = this.m.z_crit === null ? "n/a" : fmt(this.m.z_crit);
        title.textContent = `Z-test per pixel (Mitsuba's criterion, z limit ${lim})`;
        c.setAttribute("aria-label", "Z-test legend: magenta fails, grey passes");
        return;
      }
      barBox.hidden = false;
      legend.hidden = true;
      const lut = LUT[this.errmap], img = ctx.createImageData(256, 1);
      for (let i = 0; i < 256; i++) {
        img.data.set([lut[3 * i], lut[3 * i + 1], lut[3 * i + 2], 255], 4 * i);
      }
      c.width = 256;
      c.height = 1;
      ctx.putImageData(img, 0, 0);
      const s = this.scaleValue(), sm = this.m.scales[this.errmap];
      let labels, what;
      if (this.errmap === "rel") {
        labels = [`\u2264\u2212${pct(s)}`, "0", `\u2265+${pct(s)}`];
        what = "relative error of luminance (ours \u2212 Mitsuba) / \u221a(Y\u00b2 + 0.01)";
      } else {
        labels = ["0", short(s / 2), `\u2265${short(s)}`];
        what = "HDR-FLIP (FLIP's magma map)";
      }
      ticks.forEach((t, i) => { t.textContent = labels[i]; });
      const how = this.scale === "auto"
        ? `scale ${short(s)}: the 99.5th percentile (${short(sm.p)}) rounded up`
        : "scale: the full range";
      title.textContent = `${what}; ${how}; largest value ${short(sm.max)}`;
      c.setAttribute("aria-label", `colour bar, ${what}, from ${labels[0]} to ${labels[2]}`);
    }

    // -------------------------------------------------------------- transform
    base() {
      const max = this.side ? MAX_CSS.side : MAX_CSS.single;
      return Math.max(1, Math.min(8, Math.floor(max / this.W)));
    }
    layout() {
      const b = this.base(), dpr = window.devicePixelRatio || 1;
      const cw = Math.min(this.W * b, 960), ch = Math.min(this.H * b, 960);
      for (const v of VIEWS) {
        const c = this.canvas[v];
        c.style.width = cw + "px";
        c.style.height = ch + "px";
        c.width = Math.round(cw * dpr);
        c.height = Math.round(ch * dpr);
      }
      this.cssW = cw;
      this.cssH = ch;
    }
    reset() {
      this.zoom = this.base();
      this.cx = this.W / 2;
      this.cy = this.H / 2;
      this.draw();
    }
    clamp() {
      const b = this.base();
      this.zoom = Math.min(b * 64, Math.max(b, this.zoom));
      this.cx = Math.min(this.W, Math.max(0, this.cx));
      this.cy = Math.min(this.H, Math.max(0, this.cy));
    }
    /** Zoom by ``f`` keeping the image point under CSS position (mx, my) fixed. */
    zoomAt(f, mx, my) {
      const px = this.cx + (mx - this.cssW / 2) / this.zoom;
      const py = this.cy + (my - this.cssH / 2) / this.zoom;
      this.zoom *= f;
      this.clamp();
      this.cx = px - (mx - this.cssW / 2) / this.zoom;
      this.cy = py - (my - this.cssH / 2) / this.zoom;
      this.clamp();
      this.draw();
    }
    draw() {
      if (!this.ready) return;
      const t = `${this.zoom} ${this.cx} ${this.cy}`;
      for (const v of VIEWS) {
        const c = this.canvas[v], ctx = c.getContext("2d"), z = this.zoom * (c.width / this.cssW);
        ctx.setTransform(1, 0, 0, 1, 0, 0);
        ctx.fillStyle = "#2b2b2b";
        ctx.fillRect(0, 0, c.width, c.height);
        ctx.imageSmoothingEnabled = false;
        ctx.setTransform(z, 0, 0, z, c.width / 2 - this.cx * z, c.height / 2 - this.cy * z);
        ctx.drawImage(this.src[v], 0, 0);
        c.dataset.transform = t;
      }
    }
    /** Image pixel under a pointer event, or null. */
    pixelOf(ev) {
      const r = ev.target.getBoundingClientRect();
      const x = Math.floor(this.cx + (ev.clientX - r.left - this.cssW / 2) / this.zoom);
      const y = Math.floor(this.cy + (ev.clientY - r.top - this.cssH / 2) / this.zoom);
      return x >= 0 && y >= 0 && x < this.W && y < this.H ? [x, y] : null;
    }

    // -------------------------------------------------------------- state changes
    setView(v) {
      if (v !== this.view) {
        this.prev = this.view;
        this.view = v;
      }
      this.updateControls();
    }
    flipViews() {
      [this.view, this.prev] = [this.prev, this.view];
      this.updateControls();
    }
    setSide(on) {
      const f = this.zoom / this.base();
      this.side = on;
      this.layout();
      this.zoom = f * this.base();
      this.clamp();
      this.draw();
      this.updateControls();
    }
    setEV(ev) {
      this.ev = Math.max(-10, Math.min(10, ev));
      this.evInput.value = String(this.ev);
      this.paintImage("ours");
      this.paintImage("ref");
      if (this.errmap === "z") this.paintError();
      this.draw();
      this.updateControls();
    }
    setErrmap(e) {
      this.errmap = e;
      el(this.sec, "select[data-ctl=errmap]").value = e;
      this.paintError();
      this.draw();
      this.updateControls();
    }
    updateControls() {
      const sec = this.sec;
      sec.querySelectorAll("button[data-view]").forEach((b) => {
        b.setAttribute("aria-pressed", String(b.dataset.view === this.view));
      });
      el(sec, "button[data-ctl=side]").setAttribute("aria-pressed", String(this.side));
      this.viewerEl.classList.toggle("side", this.side);
      for (const v of VIEWS) {
        const pane = this.canvas[v].parentElement;
        pane.hidden = !this.side && v !== this.view;
        pane.classList.toggle("current", v === this.view);
        const what = v === "err" ? `${ERR_NAME[this.errmap]} error map` : VIEW_NAME[v];
        this.canvas[v].setAttribute(
          "aria-label",
          `${this.m.name}: ${what}, ${this.W} by ${this.H} pixels` +
            (v === "err" ? "" : `, exposure ${this.ev >= 0 ? "+" : ""}${this.ev} EV`));
      }
      el(sec, "figcaption[data-pane=err]").textContent = `${ERR_NAME[this.errmap]} error map`;
      this.evOut.value = `${this.ev >= 0 ? "+" : "\u2212"}${Math.abs(this.ev).toFixed(2)} EV`;
      el(sec, ".status-live").textContent =
        `showing ${this.side ? "all three side by side" : VIEW_NAME[this.view]}`;
      el(sec, "select[data-ctl=scale]").disabled = this.errmap === "z";
    }

    showPixel(p) {
      if (!p) {
        this.readout.textContent = "Hover a pixel for its values; drag to pan, wheel to zoom.";
        return;
      }
      const [x, y] = p, i = y * this.W + x, m = this.m;
      const o = this.ours.map((a) => a[i]), r = this.ref.map((a) => a[i]);
      const rel = this.rel[i];
      let zt = "Z-test not run (the reference has no spp or variance)";
      if (m.z_crit !== null && m.ref_spp) {
        const z = [0, 1, 2].map((c) => Math.abs(o[c] - r[c]) *
          Math.sqrt(m.test_spp / Math.max(this.var[c][i] * m.ref_spp, m.z_floor)));
        zt = `z ${z.map((v) => v.toFixed(2)).join(" ")} (limit ${m.z_crit.toFixed(2)}): ` +
          `Z-test ${this.zok[i] ? "pass" : "FAIL"}`;
      }
      this.readout.textContent =
        `pixel x ${x}, y ${y}   linear RGB (half-float copies)\n` +
        `ours ${o.map(fmt).join(" ")}   Mitsuba ${r.map(fmt).join(" ")}\n` +
        `HDR-FLIP ${fmt(this.flip[i])}   ` +
        `relative error (Y) ${rel < 0 ? "\u2212" : "+"}${pct(rel)}   ${zt}`;
    }

    // -------------------------------------------------------------- events
    bind() {
      const sec = this.sec;
      sec.addEventListener("pointerenter", () => setActive(this));
      sec.addEventListener("focusin", () => setActive(this));
      sec.querySelectorAll("button[data-view]").forEach((b) =>
        b.addEventListener("click", () => this.setView(b.dataset.view)));
      el(sec, "button[data-ctl=flip]").addEventListener("click", () => this.flipViews());
      el(sec, "button[data-ctl=side]").addEventListener("click", () => this.setSide(!this.side));
      el(sec, "button[data-ctl=zoomin]").addEventListener("click", () =>
        this.zoomAt(2, this.cssW / 2, this.cssH / 2));
      el(sec, "button[data-ctl=zoomout]").addEventListener("click", () =>
        this.zoomAt(0.5, this.cssW / 2, this.cssH / 2));
      el(sec, "button[data-ctl=reset]").addEventListener("click", () => this.reset());
      this.evInput.addEventListener("input", () => this.setEV(parseFloat(this.evInput.value)));
      el(sec, "select[data-ctl=errmap]").addEventListener("change", (e) =>
        this.setErrmap(e.target.value));
      el(sec, "select[data-ctl=scale]").addEventListener("change", (e) => {
        this.scale = e.target.value;
        this.paintError();
        this.draw();
      });
      for (const v of VIEWS) {
        const c = this.canvas[v];
        let drag = null;
        c.addEventListener("wheel", (e) => {
          if (!this.ready) return;
          e.preventDefault();
          const r = c.getBoundingClientRect();
          const d = e.deltaMode === 1 ? e.deltaY * 33 : e.deltaY;
          this.zoomAt(Math.pow(2, -d / 200), e.clientX - r.left, e.clientY - r.top);
        }, { passive: false });
        c.addEventListener("pointerdown", (e) => {
          drag = { x: e.clientX, y: e.clientY, cx: this.cx, cy: this.cy };
          c.setPointerCapture(e.pointerId);
          c.classList.add("dragging");
        });
        c.addEventListener("pointermove", (e) => {
          if (!this.ready) return;
          if (drag) {
            this.cx = drag.cx - (e.clientX - drag.x) / this.zoom;
            this.cy = drag.cy - (e.clientY - drag.y) / this.zoom;
            this.clamp();
            this.draw();
          }
          this.showPixel(this.pixelOf(e));
        });
        const end = () => { drag = null; c.classList.remove("dragging"); };
        c.addEventListener("pointerup", end);
        c.addEventListener("pointercancel", end);
        c.addEventListener("pointerleave", () => { if (!drag) this.showPixel(null); });
      }
    }
  }

  function pct(v) {
    const a = Math.abs(v) * 100;
    return (a >= 10 ? a.toFixed(1) : a >= 1 ? a.toFixed(2) : a.toPrecision(3)) + " %";
  }

  // ------------------------------------------------------------------ page
  const viewers = [];
  let active = null;
  function setActive(v) { active = v; }

  const KEYS = {
    1: (v) => v.setView("ours"),
    2: (v) => v.setView("ref"),
    3: (v) => v.setView("err"),
    f: (v) => v.flipViews(),
    s: (v) => v.setSide(!v.side),
    m: (v) => v.setErrmap({ flip: "rel", rel: "z", z: "flip" }[v.errmap]),
    "+": (v) => v.zoomAt(2, v.cssW / 2, v.cssH / 2),
    "=": (v) => v.zoomAt(2, v.cssW / 2, v.cssH / 2),
    "-": (v) => v.zoomAt(0.5, v.cssW / 2, v.cssH / 2),
    0: (v) => v.reset(),
    "]": (v) => v.setEV(v.ev + 0.5),
    "[": (v) => v.setEV(v.ev - 0.5),
  };
  document.addEventListener("keydown", (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target;
    if (t && (t.tagName === "SELECT" || t.tagName === "TEXTAREA" ||
              (t.tagName === "INPUT" && t.type !== "range"))) return;
    const act = KEYS[e.key];
    const v = active && !active.sec.hidden ? active : viewers.find((x) => !x.sec.hidden);
    if (!act || !v || !v.ready) return;
    e.preventDefault();
    act(v);
  });

  // summary table: sorting and pass/fail filtering
  function setupTable() {
    const table = document.getElementById("summary-table");
    if (!table) return;
    const tbody = table.tBodies[0];
    table.querySelectorAll("th button.sort").forEach((b, col) => {
      b.addEventListener("click", () => {
        const th = b.parentElement;
        const dir = th.getAttribute("aria-sort") === "ascending" ? "descending" : "ascending";
        table.querySelectorAll("th").forEach((h) => h.removeAttribute("aria-sort"));
        th.setAttribute("aria-sort", dir);
        const num = b.dataset.type === "num", sign = dir === "ascending" ? 1 : -1;
        const key = (row) => {
          const v = row.cells[col].dataset.v;
          return num ? (v === "" ? Infinity : parseFloat(v)) : v;
        };
        const rows = Array.from(tbody.rows);
        rows.sort((a, z) => {
          const ka = key(a), kz = key(z);
          return sign * (num ? ka - kz || 0 : String(ka).localeCompare(String(kz)));
        });
        rows.forEach((r) => tbody.appendChild(r));
      });
    });
    const buttons = document.querySelectorAll("button[data-filter]");
    buttons.forEach((b) => b.addEventListener("click", () => {
      const f = b.dataset.filter;
      buttons.forEach((x) => x.setAttribute("aria-pressed", String(x === b)));
      let shown = 0;
      Array.from(tbody.rows).forEach((r) => {
        const hide = f !== "all" && r.dataset.result !== f;
        r.hidden = hide;
        shown += hide ? 0 : 1;
      });
      document.querySelectorAll("section.scene").forEach((s) => {
        s.hidden = f !== "all" && s.dataset.result !== f;
      });
      document.getElementById("filter-count").textContent =
        `showing ${shown} of ${tbody.rows.length} scenes`;
    }));
  }

  async function main() {
    setupTable();
    const bySection = new Map();
    document.querySelectorAll("section.scene[data-index]").forEach((s) =>
      bySection.set(Number(s.dataset.index), s));
    if (typeof DecompressionStream === "undefined") {
      document.querySelectorAll(".readout").forEach((r) => {
        r.textContent = "This browser has no DecompressionStream: the viewer cannot decode " +
          "its data. The PNG files beside index.html show the images.";
      });
      return;
    }
    DATA.scenes.forEach((meta, i) => {
      const v = new Viewer(bySection.get(i), meta);
      viewers.push(v);
    });
    active = viewers[0] || null;
    await Promise.all(viewers.map((v) => v.load().catch((e) => {
      v.readout.textContent = "could not decode this scene's data: " + e;
      throw e;
    })));
    viewers.forEach((v) => v.showPixel(null));
    document.body.dataset.ready = "1";
  }

  window.rtReport = { viewers, displayByte, ready: main() };
})();
