"""Seconds to build `autocop report` on the driving assistant's full demo plus an online run, figure
by figure, and (with --screenshot) the screenshot of the page that docs/commands/report.md shows.

    python benchmarks/report_page.py [--screenshot docs/report-driving.png]

The inputs: `autocop demo --sim driving` (record 8000 ticks, learn 8000 decisions with
--curve, evaluate 10 seeds) and `autocop online --sim driving --ticks 40000 --change
20000:speed_limit=50 --timeline`; the report of all of it. The screenshot is headless
Chromium's (Debian's chromium package), 1100 pixels wide, trimmed below the page's end.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

from autocop_cli.demo import demo
from autocop_cli.online import Change, online
from autocop_cli.report import build_report

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--hide-scrollbars"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--screenshot", type=Path, help="write the page's screenshot (PNG) here")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        demo(("driving",), work)
        folder = work / "driving"
        timeline = folder / "timeline.jsonl"
        online("driving", 40000, out=work / "online", changes=[Change(20000, "speed_limit", 50)], timeline=timeline, seed=0)

        done_at: list[float] = []  # when each figure was drawn (the report's progress callback)
        started = time.perf_counter()
        result = build_report(folder / "evaluation.json", work / "report", progress=lambda done, total: done_at.append(time.perf_counter()))
        total = time.perf_counter() - started
        print(f"{'figure':<16} {'seconds':>8}")
        for name, began, ended in zip(result.figures, [started] + done_at, done_at):
            print(f"{name:<16} {ended - began:>8.2f}")
        size = sum((result.out_dir / name).stat().st_size for name in result.files)
        print(f"{'whole report':<16} {total:>8.2f}  ({len(result.files)} files, {size / 1e6:.2f} MB; "
              f"page {result.page.stat().st_size / 1e6:.2f} MB)")
        if args.screenshot:
            screenshot(result.page, args.screenshot, work / "profile")
            print(f"wrote {args.screenshot}")


def screenshot(page: Path, out: Path, profile: Path) -> None:
    from PIL import Image, ImageChops

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        raise SystemExit("needs Debian's chromium: apt-get install chromium")
    raw = profile.parent / "raw.png"
    subprocess.run([chromium, *FLAGS, f"--user-data-dir={profile}", "--window-size=1100,7000",
                    f"--screenshot={raw}", page.resolve().as_uri()], check=True, capture_output=True, timeout=120)
    image = Image.open(raw).convert("RGB")
    content = ImageChops.difference(image, Image.new("RGB", image.size, "white")).getbbox()
    bottom = min(image.height, (content[3] if content else image.height) + 24)
    out.parent.mkdir(parents=True, exist_ok=True)
    image.crop((0, 0, image.width, bottom)).save(out, optimize=True)


if __name__ == "__main__":
    main()
