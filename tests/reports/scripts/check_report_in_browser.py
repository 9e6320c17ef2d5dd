#!/usr/bin/python3
"""Opens a grainwave report in headless Chromium at a given width and checks what a reader sees.

    check_report_in_browser.py REPORT_DIR [--width 1400] [--screenshot FILE.png]
    check_report_in_browser.py --run-suite SUITE.yaml --grainwave EXE --work DIR [...]

With --run-suite it first runs `grainwave verify SUITE --out DIR/results` (exit 0 or 1: a failed
check is part of what the report must show) and checks DIR/results/report.

Checks, with their thresholds decided before any report was measured:
  - the page opens on its verdict: the first section heading is "Verdict" and it starts within
    the first 400 px (under the title and the provenance line, above the fold of any screen);
  - every link of the verdict and contents points at an element of the page;
  - no horizontal overflow: the page is no wider than the window, and no figure reaches past it;
  - no blank figure: in the full-page screenshot (in tiles of 16 000 px for a long page), at
    least 0.1 % of each figure's pixels are
    coloured (channel spread > 60 of 255). Axes, grid and text are black or grey; each series is
    drawn in a colour, and a legend-only figure (every series empty) colours at most ~60 px per
    entry, under 0.1 % of an 800 x 560 figure for six entries.
Exit 0 when all hold; 1 with one line per failure; 2 when Chromium or the report is missing.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

try:
    from PIL import Image
except ImportError:  # scripts/setup installs python3-pil
    sys.exit("check_report_in_browser: needs python3-pil (scripts/setup installs it)")

VERDICT_TOP_PX = 400
COLOURED_FRACTION = 0.001
COLOUR_SPREAD = 60
# A page taller than this is screenshot in tiles (the page shifted up by a CSS transform for
# each): one window of the whole paper report (136 000 px) would be a 570 MB image.
TILE_PX = 16000

# Runs in the page after load; its result is written into the DOM that --dump-dom prints.
PROBE = """<script>
window.addEventListener('load', () => {
  const d = document.documentElement;
  const figures = [...document.querySelectorAll('figure svg')].map((s, i) => {
    const r = s.getBoundingClientRect();
    const caption = s.parentElement.querySelector('figcaption');
    return {index: i, x: r.left + scrollX, y: r.top + scrollY, w: r.width, h: r.height,
            caption: caption ? caption.textContent : ''};
  });
  const headings = [...document.querySelectorAll('h2')].map(h => ({
      text: h.textContent, y: h.getBoundingClientRect().top + scrollY}));
  const broken = [...document.querySelectorAll('a[href^="#"]')]
      .map(a => a.getAttribute('href').slice(1))
      .filter(id => !document.getElementById(id));
  const probe = {width: d.scrollWidth, height: d.scrollHeight, figures, headings, broken};
  const out = document.createElement('pre');
  out.id = 'grainwave-probe';
  out.textContent = JSON.stringify(probe);
  document.body.appendChild(out);
});
</script>"""


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    sys.stderr.write("check_report_in_browser: no chromium (scripts/setup installs it)\n")
    sys.exit(2)


def browser(args, width, height):
    base = [chromium(), "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--disable-dev-shm-usage", f"--window-size={width},{height}"]
    run = subprocess.run(base + args, capture_output=True, text=True, timeout=300)
    if run.returncode != 0:
        sys.stderr.write(run.stderr)
        sys.exit(f"check_report_in_browser: chromium failed ({run.returncode})")
    return run.stdout


def open_altered(index, tag, extra, args, width, height):
    """Chromium on a copy of the page (beside it, so relative paths hold) with `extra` put
    before its first `tag`; the copy is removed after."""
    html = open(index, encoding="utf-8").read()
    copy = os.path.join(os.path.dirname(index), ".browser-copy.html")
    with open(copy, "w", encoding="utf-8") as f:
        f.write(html.replace(tag, extra + tag, 1))
    try:
        return browser(args + ["file://" + os.path.abspath(copy)], width, height)
    finally:
        os.remove(copy)


def probe_page(index, width):
    """Layout facts of the page at this width (probe script appended to a copy of it)."""
    dom = open_altered(index, "</body>", PROBE, ["--virtual-time-budget=10000", "--dump-dom"],
                       width, 1000)
    start = dom.find('<pre id="grainwave-probe">')
    if start < 0:
        sys.exit("check_report_in_browser: the page's probe did not run")
    text = dom[start + len('<pre id="grainwave-probe">'):dom.index("</pre>", start)]
    return json.loads(text.replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&"))


def coloured_pixels(image, box):
    crop = image.crop(box).convert("RGB")
    return sum(1 for r, g, b in crop.getdata() if max(r, g, b) - min(r, g, b) > COLOUR_SPREAD)


def screenshot_tiles(index, width, height, screenshot):
    """The page as (top, image) tiles of at most TILE_PX, the first saved as `screenshot`, the
    others beside it as NAME-2.png, NAME-3.png, ..."""
    tiles = []
    for k, top in enumerate(range(0, height, TILE_PX)):
        name = screenshot if k == 0 else screenshot.replace(".png", f"-{k + 1}.png")
        shift = f"<style>body{{transform:translateY(-{top}px)}}</style>"
        open_altered(index, "</head>", shift, [f"--screenshot={name}"], width,
                     min(TILE_PX, height - top))
        tiles.append((top, Image.open(name)))
    return tiles


def coloured_fraction(tiles, box):
    """Coloured share of a page rectangle (x0, y0, x1, y1) that may span tiles."""
    x0, y0, x1, y1 = box
    coloured = 0
    for top, image in tiles:
        a, b = max(y0, top), min(y1, top + image.height)
        if a < b:
            coloured += coloured_pixels(image, (x0, a - top, x1, b - top))
    area = (x1 - x0) * (y1 - y0)
    return coloured / area if area > 0 else 0.0


def check(report_dir, width, screenshot):
    index = os.path.join(report_dir, "index.html")
    if not os.path.exists(index):
        sys.stderr.write(f"check_report_in_browser: {index}: no such report\n")
        sys.exit(2)
    page = probe_page(index, width)
    failures = []
    headings = page["headings"]
    if not headings or headings[0]["text"] != "Verdict":
        failures.append(f"first section is {headings[0]['text'] if headings else 'none'!r}, "
                        "not 'Verdict'")
    elif headings[0]["y"] > VERDICT_TOP_PX:
        failures.append(f"the verdict starts {headings[0]['y']:.0f} px down (> {VERDICT_TOP_PX})")
    for target in page["broken"]:
        failures.append(f"link to #{target}: no such element")
    if page["width"] > width:
        failures.append(f"horizontal overflow: the page is {page['width']} px wide at {width} px")
    tiles = screenshot_tiles(index, width, page["height"], screenshot)
    for fig in page["figures"]:
        name = fig["caption"] or f"figure {fig['index']}"
        if fig["x"] + fig["w"] > width + 0.5:
            failures.append(f"{name}: reaches {fig['x'] + fig['w']:.0f} px (> {width})")
        if fig["w"] < 1 or fig["h"] < 1:
            failures.append(f"{name}: not laid out ({fig['w']:.0f} x {fig['h']:.0f} px)")
            continue
        box = (int(fig["x"]), int(fig["y"]), int(fig["x"] + fig["w"]), int(fig["y"] + fig["h"]))
        share = coloured_fraction(tiles, box)
        if share < COLOURED_FRACTION:
            failures.append(f"{name}: blank ({100 * share:.3f} % coloured pixels)")
    return failures, page


def run_suite(args):
    results = os.path.join(args.work, "results")
    shutil.rmtree(results, ignore_errors=True)
    run = subprocess.run([args.grainwave, "verify", args.run_suite, "--out", results,
                          "--threads", "2"], capture_output=True, text=True)
    if run.returncode not in (0, 1):
        sys.stderr.write(run.stdout + run.stderr)
        sys.exit(f"check_report_in_browser: grainwave verify exited {run.returncode}")
    return os.path.join(results, "report")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("report_dir", nargs="?")
    parser.add_argument("--width", type=int, default=1400)
    parser.add_argument("--screenshot")
    parser.add_argument("--run-suite")
    parser.add_argument("--grainwave")
    parser.add_argument("--work")
    args = parser.parse_args()
    if args.run_suite:
        if not args.grainwave or not args.work:
            parser.error("--run-suite needs --grainwave and --work")
        os.makedirs(args.work, exist_ok=True)
        report_dir = run_suite(args)
    elif args.report_dir:
        report_dir = args.report_dir
    else:
        parser.error("give REPORT_DIR or --run-suite")
    screenshot = args.screenshot or os.path.join(report_dir, f"screenshot-{args.width}px.png")
    failures, page = check(report_dir, args.width, screenshot)
    print(f"{report_dir}: {len(page['figures'])} figures, page {page['width']} x "
          f"{page['height']} px at {args.width} px; screenshot {screenshot}")
    for f in failures:
        print("FAIL " + f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
