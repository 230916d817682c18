"""The replay page of the evaluation flight (crates/cli/src/replay.rs,
`quadrotor-fmu replay`) in a real browser: Debian's headless chromium driven by
Playwright (never a browser build of Playwright's own).

The CSVs come from two `quadrotor-fmu cosim` runs of
examples/scenarios/evaluation.toml on the packaged FMUs, basic and enhanced
(load-map rotors, as in the demo): that is the demo's flight without its
release packaging and its two quadratic-rotor flights. The page is written
to a temporary directory (target/demo/replay.html stays the demo's own); its
screenshot goes to target/demo/replay.png for a person to look at.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from cosim_helpers import REPO, SCENARIOS, cli, fmu_dir_with, read_csv

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
SCREENSHOT = REPO / "target" / "demo" / "replay.png"
ENHANCED = ["--set", "autopilot.enhanced_altitude=true", "--set", "autopilot.enhanced_azimuth=true"]


@pytest.fixture(scope="module")
def csv_dir(fmu_path, ap_fmu_path, tmp_path_factory) -> Path:
    """evaluation_{basic,enhanced}_loadmap.csv (one row per 10 ms) flown by
    the project's master on the packaged FMUs."""
    tmp = tmp_path_factory.mktemp("replay")
    fmus = fmu_dir_with(tmp / "fmus", fmu_path, ap_fmu_path)
    out = tmp / "csv"
    scenario = str(SCENARIOS / "evaluation.toml")
    for name, sets in [("basic", []), ("enhanced", ENHANCED)]:
        cli("cosim", scenario, "--fmu-dir", str(fmus), "--csv", str(out / f"evaluation_{name}_loadmap.csv"), *sets)
    return out


@pytest.fixture(scope="module")
def page_path(csv_dir) -> Path:
    """The page, written by `quadrotor-fmu replay --from <csv_dir>`."""
    out = csv_dir.parent / "replay.html"
    cli("replay", "--from", str(csv_dir), "--out", str(out))
    return out


@pytest.fixture(scope="module")
def flights(csv_dir):
    """name -> {column: array} of the CSVs the page was built from."""
    result = {}
    for name in ["basic", "enhanced"]:
        names, t, rows = read_csv(csv_dir / f"evaluation_{name}_loadmap.csv")
        result[name] = {"time": t, **{n: rows[:, j] for j, n in enumerate(names)}}
    return result


def embedded_data(html: str) -> dict:
    m = re.search(r'<script type="application/json" id="replay-data">(.*?)</script>', html, re.S)
    assert m, "no embedded data"
    return json.loads(m.group(1))


def at(flight: dict, column: str, t: float) -> float:
    """The CSV's value at a row time t [s] (exactly on a row)."""
    k = int(np.argmin(np.abs(flight["time"] - t)))
    assert abs(flight["time"][k] - t) < 1e-9
    return float(flight[column][k])


def test_page_embeds_the_flights_and_is_deterministic(page_path, csv_dir, flights, tmp_path):
    html = page_path.read_text(encoding="utf-8")
    size = page_path.stat().st_size
    print(f"replay.html: {size / 1e3:.0f} kB")
    assert size < 1_500_000, f"{size} bytes"
    # the same CSVs give the same page, byte for byte
    again = tmp_path / "again.html"
    cli("replay", "--from", str(csv_dir), "--out", str(again))
    assert again.read_bytes() == page_path.read_bytes()
    # nothing loaded from anywhere: no external script, style sheet, image, font
    for needle in ["src=", "href=", "http://", "https://", "@import", "url("]:
        assert needle not in html, needle
    data = embedded_data(html)
    assert [f["name"] for f in data["flights"]] == ["basic", "enhanced"]
    assert data["vehicle"] == {"arm_length": 0.3, "rotor_radius": 0.1905}
    for f in data["flights"]:
        c = f["columns"]
        t = np.array(c["t"])
        assert t[0] == 0.0 and t[-1] == 40.0, "the first and the last row are kept"
        assert np.all(np.diff(t) <= 0.02 + 1e-9) and np.all(np.diff(t) > 0.0199)
        assert len(t) == 2001
        src = flights[f["name"]]
        for key, column, tol in [("x", "plant.x", 5e-4), ("h", "plant.altitude", 5e-4), ("phi", "plant.phi", 5e-6),
                                 ("psi", "plant.psi", 5e-6), ("w3", "plant.omega_3", 0.05)]:
            for k in [0, 400, 1000, 2000]:
                assert abs(c[key][k] - at(src, column, t[k])) <= tol + 1e-12, (f["name"], key, t[k])


def table_value(html: str, run: str, row: str) -> float:
    """A cell of the page's table: the row whose heading starts with `row`."""
    m = re.search(r"<tr><th>" + re.escape(row) + r'.*?</th>(.*?)</tr>', html)
    assert m, row
    cell = re.search(r'<td data-run="' + run + r'">([-0-9.]+)</td>', m.group(1))
    assert cell, (run, row)
    return float(cell.group(1))


def test_table_shows_the_ise_of_the_csvs(page_path, flights):
    """The table's ISE (computed by replay.rs from the CSV rows) against the
    trapezoid rule here, and the paper's claim: lower with the enhancements."""
    html = page_path.read_text(encoding="utf-8")
    ise = {}
    for name, f in flights.items():
        h, t = f["plant.altitude"], f["time"]
        want = float(np.trapezoid((h - h[0]) ** 2, t))
        got = table_value(html, f"evaluation_{name}_loadmap", "ISE altitude")
        assert abs(got - want) <= 5e-5 + 1e-4 * want, (name, got, want)
        ise[name] = got
        speed = float(np.max(np.hypot(f["plant.v_n"], f["plant.v_e"])))
        assert abs(table_value(html, f"evaluation_{name}_loadmap", "peak horizontal speed") - speed) < 5e-5
    assert ise["enhanced"] < 0.5 * ise["basic"], ise


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.is_file():
        pytest.fail(f"{CHROMIUM} is missing (cargo xtask test installs Debian's chromium)", pytrace=False)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture
def page(browser, page_path):
    """The page opened from file://, ready (first frame drawn); after the
    test, no console error, no page error and no request but file:// ones."""
    context = browser.new_context(viewport={"width": 1400, "height": 1000}, device_scale_factor=1)
    pg = context.new_page()
    errors, requests = [], []
    pg.on("console", lambda m: m.type == "error" and errors.append(f"console: {m.text}"))
    pg.on("pageerror", lambda e: errors.append(f"page error: {e}"))
    pg.on("request", lambda r: requests.append(r.url))
    pg.goto(page_path.as_uri())
    try:
        pg.wait_for_function("document.body.dataset.ready === '1'", timeout=20_000)
    except Exception as e:  # noqa: BLE001 - a script error is the likely cause: name it
        pytest.fail(f"the page never drew its first frame ({e}); errors: {errors}", pytrace=False)
    yield pg
    assert errors == []
    assert all(u.startswith("file://") for u in requests), requests
    assert pg.locator("#error-banner").is_hidden()
    context.close()


def state(pg) -> dict:
    return pg.evaluate("() => JSON.parse(JSON.stringify(window.replay))")


def set_slider(pg, t: float) -> None:
    pg.eval_on_selector(
        "#time-slider",
        "(el, t) => { el.value = String(t); el.dispatchEvent(new Event('input', {bubbles: true})); }",
        t,
    )


def pixels(pg, selector: str) -> np.ndarray:
    """The element's pixels as an RGB array (Playwright's screenshot, PNG)."""
    import io

    from PIL import Image

    png = pg.locator(selector).screenshot()
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def distinct_colours(img: np.ndarray) -> int:
    packed = (img[..., 0] << 16) | (img[..., 1] << 8) | img[..., 2]
    return len(np.unique(packed))


def test_page_renders(page):
    from PIL import Image

    SCREENSHOT.parent.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SCREENSHOT), full_page=True)
    img = np.asarray(Image.open(SCREENSHOT).convert("RGB")).astype(int)
    assert img.shape[1] == 1400 and img.shape[0] > 1000
    colours = distinct_colours(img)
    not_white = float(np.mean(np.any(img < 245, axis=2)))
    print(f"screenshot {img.shape[1]}x{img.shape[0]}: {colours} colours, {not_white:.0%} not white")
    assert colours > 500, colours
    assert not_white > 0.25, not_white
    # each 3-D view: sky, ground, both vehicles' colours
    for name, colour in [("basic", (200, 30, 30)), ("enhanced", (20, 80, 200))]:
        view = pixels(page, f"#view-{name}")
        assert distinct_colours(view) > 200
        near = np.all(np.abs(view - np.array(colour)) < 40, axis=2)
        assert near.sum() > 50, f"{name}: {near.sum()} pixels of its colour"
    # six plots, each with curves of both colours
    assert page.locator("#plots canvas").count() == 6
    st = state(page)
    assert st["time"] == 0 and st["tEnd"] == 40
    for v in st["vehicles"]:
        assert abs(v["altitude"] - 50) < 1e-9 and v["x"] == 0 and v["y"] == 0 and v["z"] == -50
        assert v["phi"] == 0 and v["theta"] == 0 and v["psi"] == 0
        assert v["screen"]["centre"] is not None and len(v["screen"]["rotors"]) == 4
    # the table is on the page
    assert page.locator("#ise-table td").count() >= 10


def test_slider_moves_both_vehicles(page, flights):
    before = state(page)
    pix_before = {n: pixels(page, f"#view-{n}") for n in ["basic", "enhanced"]}
    set_slider(page, 8.0)
    after = state(page)
    assert after["time"] == pytest.approx(8.0)
    assert page.locator("#time-readout").inner_text() == "8.00 s"
    for v0, v1 in zip(before["vehicles"], after["vehicles"]):
        f = flights[v1["name"]]
        # the recorded state at t = 8 s (rounded as embedded)
        for key, column, tol in [("x", "plant.x", 1e-3), ("y", "plant.y", 1e-3), ("altitude", "plant.altitude", 1e-3),
                                 ("phi", "plant.phi", 1e-5), ("theta", "plant.theta", 1e-5), ("psi", "plant.psi", 1e-5)]:
            assert v1[key] == pytest.approx(at(f, column, 8.0), abs=tol), (v1["name"], key)
        assert v1["phi"] > 0.7 and v1["theta"] > 0.7, "45 deg roll and pitch held"
        assert np.hypot(v1["x"], v1["y"]) > 30, "flown away from the start"
        # the attitude shows on the screen: the nose moved relative to the centre
        nose = lambda v: np.subtract([v["screen"]["nose"]["x"], v["screen"]["nose"]["y"]],
                                     [v["screen"]["centre"]["x"], v["screen"]["centre"]["y"]])
        assert np.linalg.norm(nose(v1) - nose(v0)) > 3, (nose(v0), nose(v1))
    for n, p0 in pix_before.items():
        p1 = pixels(page, f"#view-{n}")
        changed = float(np.mean(np.any(p0 != p1, axis=2)))
        assert changed > 0.05, f"{n}: {changed:.1%} of the 3-D view changed"
    # Playwright's own fill of the range input goes the same way
    page.locator("#time-slider").fill("20")
    assert state(page)["time"] == pytest.approx(20.0)


def test_plots_follow_hover_and_click(page):
    plot = page.locator("#plot-roll canvas")
    box = plot.bounding_box()
    readout = page.locator("#plot-roll .readout")
    assert readout.inner_text().startswith("t = 0.00 s: basic 0.00° · enhanced 0.00°")
    # hover: the values at the time under the mouse (45 deg at 8 s)
    left, right = box["x"] + 56, box["x"] + box["width"] - 12  # the plot area (MARGIN in replay.js)
    x8 = left + (right - left) * 8 / 40
    page.mouse.move(x8, box["y"] + box["height"] / 2)
    text = readout.inner_text()
    m = re.match(r"hover t = ([0-9.]+) s: basic ([-0-9.]+)° · enhanced ([-0-9.]+)° · φ_ref ([-0-9.]+)°", text)
    assert m, text
    assert abs(float(m.group(1)) - 8) < 0.1 and abs(float(m.group(4)) - 45) < 1e-6
    assert abs(float(m.group(2)) - 45) < 1.5 and abs(float(m.group(3)) - 45) < 1.5
    assert state(page)["time"] == 0, "hovering does not move the time"
    # click: sets the time, moves the slider, the vehicles and every cursor
    other = pixels(page, "#plot-pitch canvas")
    page.mouse.click(left + (right - left) * 0.25, box["y"] + box["height"] / 2)
    st = state(page)
    assert abs(st["time"] - 10) < 0.1
    # the slider shows it, to its 20 ms step
    assert float(page.locator("#time-slider").input_value()) == pytest.approx(st["time"], abs=0.02)
    assert st["vehicles"][0]["x"] < -50
    assert np.any(other != pixels(page, "#plot-pitch canvas")), "the pitch plot's cursor moved"
    page.mouse.move(0, 0)
    assert readout.inner_text().startswith(f"t = {st['time']:.2f} s")


def test_play_and_pause(page):
    page.locator("#play-pause").click()
    page.wait_for_timeout(700)
    st = state(page)
    assert st["playing"] and 0.2 < st["time"] < 5, st["time"]
    page.locator("#play-pause").click()
    stopped = state(page)
    assert not stopped["playing"]
    page.wait_for_timeout(300)
    assert state(page)["time"] == stopped["time"]
    assert page.locator("#play-pause").inner_text() == "Play"
