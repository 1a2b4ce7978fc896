"""The widgets in a real JupyterLab and Chromium: sliders and canvas clicks change what is drawn as the model says.

Each test writes a notebook that shows one widget on ipympl's canvas (``%matplotlib widget``),
runs it, then drives the page: it types slider values, clicks the canvas at data points and
switches tools. After each step the same edit is made to a model in the test process, and the
page must agree with it: the status line shows the model's verdict, the readout the model's
mode or label at the clicked point, and the '+' and '-' shading in a screenshot of the canvas
is there exactly when the model's regions show in the window (pixel counts are compared with
an Agg rendering of the test's model). Screenshots go to build/screenshots/.
"""

from __future__ import annotations

import io
import time

import matplotlib
import numpy as np
import pytest
from matplotlib.colors import to_rgb

matplotlib.use("Agg")

from grasping import scenes  # noqa: E402
from grasping.plotting._common import MINUS, PLUS  # noqa: E402
from grasping.widgets.models import CoRModel, MomentLabelModel  # noqa: E402
from grasping.widgets.views import SUPPORTED, CoRView, MomentLabelView  # noqa: E402

pytestmark = pytest.mark.browser

FIGSIZE = (5.6, 5.4)  # the widgets' default: 560 x 540 canvas pixels
ALPHA = 0.35          # fill opacity of the regions
ABSENT = 40           # fewer region-coloured pixels than this: the region is not drawn


# --- page helpers ----------------------------------------------------------------------------

def wait_until(predicate, timeout=20.0, what="the page to update"):
    deadline = time.monotonic() + timeout
    while True:
        value = predicate()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.25)


def open_and_run(page, lab, name):
    """Open a notebook in JupyterLab, wait for the kernel, run its first cell, wait for the widget."""
    page.goto(lab.url(name))
    page.locator(".jp-Notebook .jp-Cell .cm-content").first.wait_for(timeout=90_000)
    page.get_by_text("Python 3 (ipykernel) | Idle").first.wait_for(timeout=90_000)
    run_cell(page, 0)
    page.locator(".grasping-status").first.wait_for(timeout=90_000)
    page.locator(".grasping-picture canvas").first.wait_for(timeout=30_000)


def run_cell(page, index):
    """Put the cursor in a code cell and run it with Shift+Enter."""
    page.locator(".jp-Notebook .jp-Cell .cm-content").nth(index).click()
    page.keyboard.press("Shift+Enter")


def text_of(page, cls):
    return page.locator(f".{cls}").first.inner_text().strip()


def set_slider(page, description, value):
    """Type a value into a slider's readout, as a student fine-tuning it would."""
    readout = page.locator(".widget-slider", has_text=description).first.locator(".widget-readout")
    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type(str(value))
    page.keyboard.press("Enter")


def choose_contact(page, name):
    page.locator(".widget-dropdown", has_text="contact").first.locator("select").select_option(label=name)


def choose_tool(page, label):
    page.locator(".grasping-tool button", has_text=label).first.click()


def canvas_png(page) -> bytes:
    return page.locator(".grasping-picture .jupyter-matplotlib-canvas-div").first.screenshot()


def canvas_position(view, q):
    """Where the data point q is drawn on the canvas, in CSS pixels (from an identical Agg view)."""
    x, y = view.ax.transData.transform(q)
    height = view.figure.get_size_inches()[1] * view.figure.dpi
    return {"x": float(x), "y": float(height - y)}


def click_data_point(page, view, q):
    """Click the canvas where the data point q is drawn."""
    page.locator(".grasping-picture canvas").last.click(position=canvas_position(view, q))


def add_contact_by_click(page, view, model, q, verdict):
    """The add tool and a click at data point q, mirrored in the model; waits for the verdict text."""
    choose_tool(page, "add contact")
    click_data_point(page, view, q)
    model.add_contact(q)
    wait_until(lambda: text_of(page, "grasping-status") == model.verdict(), what=verdict)


def drag_data_points(page, view, start, end, steps=8):
    """Press at one data point, move to another in small steps, release: a mouse drag."""
    box = page.locator(".grasping-picture canvas").last.bounding_box()
    a, b = canvas_position(view, start), canvas_position(view, end)
    page.mouse.move(box["x"] + a["x"], box["y"] + a["y"])
    page.mouse.down()
    for t in np.linspace(0.0, 1.0, steps + 1)[1:]:
        page.mouse.move(box["x"] + a["x"] + t * (b["x"] - a["x"]), box["y"] + a["y"] + t * (b["y"] - a["y"]))
        time.sleep(0.05)
    page.mouse.up()


def colour_pixels(png: bytes, colour, alpha=ALPHA, tol=10) -> int:
    """Pixels showing ``colour`` blended at ``alpha`` over white (a region's fill outside the body)."""
    from PIL import Image

    img = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"), dtype=float)
    target = 255.0 * (alpha * np.array(to_rgb(colour)) + (1.0 - alpha))
    return int(np.sum(np.all(np.abs(img - target) <= tol, axis=-1)))


def matches(count: int, reference: int) -> bool:
    """Browser and Agg agree: both absent, or both present within 30% of each other."""
    if reference < ABSENT:
        return count < ABSENT
    return abs(count - reference) <= 0.3 * reference


def shading(png, reference_png):
    """(plus, minus) pixel counts of a screenshot, and whether each matches the reference picture."""
    got = (colour_pixels(png, PLUS), colour_pixels(png, MINUS))
    ref = (colour_pixels(reference_png, PLUS), colour_pixels(reference_png, MINUS))
    return got, ref, matches(got[0], ref[0]) and matches(got[1], ref[1])


def wait_for_shading(page, view, shots, name):
    """Wait until the canvas shading matches an Agg rendering of the test's model; save a screenshot."""
    reference = view.png()
    result = {}

    def ok():
        png = canvas_png(page)
        result["got"], result["ref"], good = shading(png, reference)
        result["png"] = png
        return good

    try:
        wait_until(ok, what=f"the shading of step {name!r}")
    finally:
        page.locator(".grasping-widget").first.screenshot(path=str(shots / f"browser_{name}.png"))
    return result["got"], result["ref"]


def after_colon(text):
    return text.split(":", 1)[1].strip()


# --- the tests -------------------------------------------------------------------------------

COR_CELL = """%matplotlib widget
from grasping import scenes
from grasping.widgets import CoRWidget
w = CoRWidget(scenes.example_12_5())
w"""

MOMENT_CELL = """%matplotlib widget
from grasping import scenes
from grasping.widgets import MomentLabelWidget
w = MomentLabelWidget(scenes.example_12_9())
w"""


def test_cor_widget_draws_what_the_model_says(lab, page, screenshots):
    open_and_run(page, lab, lab.write_notebook("cor_widget.ipynb", COR_CELL))
    model = CoRModel.from_scene(scenes.example_12_5())      # the test's twin of the widget's model
    view = CoRView(model)
    assert text_of(page, "grasping-status") == model.verdict()
    (plus, minus), _ = wait_for_shading(page, view, screenshots, "cor_0_example_12_5")
    assert plus >= ABSENT and minus >= ABSENT               # Example 12.5: both signs feasible

    # a click reads the CoR under the pointer: inside the '+' wedge every contact breaks
    click_data_point(page, view, (-0.5, -0.3))
    want = after_colon(model.describe((-0.5, -0.3)))
    assert want == "'+' BBB, '−' infeasible"
    wait_until(lambda: after_colon(text_of(page, "grasping-readout")) == want, what="the readout")

    # a slider turns contact 1's normal to 45 degrees: the '-' region goes, the '+' region stays
    choose_contact(page, "1")
    set_slider(page, "normal (°)", 45)
    model.turn_normal(0, 45.0)
    assert model.minus.polygon.shape[0] == 0 and model.plus.polygon.shape[0] >= 3
    wait_until(lambda: text_of(page, "grasping-status") == model.verdict(), what="the verdict")
    (plus, minus), _ = wait_for_shading(page, view, screenshots, "cor_1_normal_45")
    assert plus >= ABSENT and minus < ABSENT

    # and back to 90 degrees: both regions again
    set_slider(page, "normal (°)", 90)
    model.turn_normal(0, 90.0)
    (plus, minus), _ = wait_for_shading(page, view, screenshots, "cor_2_normal_90")
    assert plus >= ABSENT and minus >= ABSENT

    # drag contact 2's dot along the table to x = 1.6: the '-' corner follows it to (1.6, 2.1)
    drag_data_points(page, view, (2.0, 0.0), (1.6, 0.0))
    model.move_contact(1, (1.6, 0.0))
    np.testing.assert_allclose(model.minus.vertices, [[1.6, 2.1]], atol=1e-12)
    wait_until(lambda: page.locator(".widget-slider", has_text="x").first.locator(".widget-readout").inner_text()
               .strip() in ("1.59", "1.60", "1.61"), what="the x slider to follow the drag")
    select = page.locator(".widget-dropdown", has_text="contact").first.locator("select")
    assert select.evaluate("s => s.options[s.selectedIndex].text") == "2"   # grabbing a dot selects its contact
    (plus, minus), _ = wait_for_shading(page, view, screenshots, "cor_3_dragged")
    assert plus >= ABSENT and minus >= ABSENT

    # the add tool and a click on the body's upper-left edge: a fourth contact closes the body (Figure 12.13)
    add_contact_by_click(page, view, model, (-0.25, 1.125), "form closure")
    assert model.closed
    (plus, minus), _ = wait_for_shading(page, view, screenshots, "cor_4_form_closure")
    assert plus < ABSENT and minus < ABSENT
    options = page.locator(".widget-dropdown", has_text="contact").first.locator("option").all_inner_texts()
    assert options == model.names == ["1", "2", "3", "4"]


def test_moment_label_widget_draws_what_the_model_says(lab, page, screenshots):
    open_and_run(page, lab, lab.write_notebook("moment_widget.ipynb", MOMENT_CELL))
    model = MomentLabelModel.from_scene(scenes.example_12_9())
    view = MomentLabelView(model)
    assert text_of(page, "grasping-status") == model.verdict()
    assert "outside the composite cone" in model.verdict()  # Example 12.9: gravity alone is not balanced
    (plus, minus), _ = wait_for_shading(page, view, screenshots, "ml_0_example_12_9")
    assert plus >= ABSENT and minus >= ABSENT
    assert colour_pixels(canvas_png(page), SUPPORTED, alpha=1.0, tol=30) < ABSENT   # the load arrow is not green

    # accelerate the fingers to the left at 2g: the required wrench enters the cone and its arrow turns green
    set_slider(page, "a_x (g)", -2)
    model.set_acceleration([-2 * 9.81, 0.0])
    assert "inside the composite cone" in model.verdict()
    wait_until(lambda: text_of(page, "grasping-status") == model.verdict(), what="the balanced verdict")
    wait_until(lambda: colour_pixels(canvas_png(page), SUPPORTED, alpha=1.0, tol=30) >= ABSENT,
               what="the green load arrow")

    # friction at the upper finger (mu = 1): the '+' labels vanish
    choose_contact(page, "2")
    set_slider(page, "μ", 1)
    model.set_mu(1.0, 1)
    assert model.regions.plus.polygon.shape[0] == 0 and model.regions.minus.polygon.shape[0] >= 3
    wait_until(lambda: text_of(page, "grasping-status") == model.verdict(), what="the verdict")
    (plus, minus), _ = wait_for_shading(page, view, screenshots, "ml_1_upper_mu_1")
    assert plus < ABSENT and minus >= ABSENT

    # a click reads the label under the pointer
    q = tuple(model.regions.minus.polygon.mean(axis=0))
    click_data_point(page, view, q)
    assert model.label_at(q) == "-"
    wait_until(lambda: "label '−'" in text_of(page, "grasping-readout"), what="the label readout")

    # a third finger pressing down on the slab: force closure, no label left anywhere
    add_contact_by_click(page, view, model, (-2.0, 0.0), "force closure")
    assert model.force_closure
    (plus, minus), _ = wait_for_shading(page, view, screenshots, "ml_2_force_closure")
    assert plus < ABSENT and minus < ABSENT


SKETCH_CELLS = ("""%matplotlib widget
from grasping import scenes
from grasping.widgets import CoRWidget
w = CoRWidget(scenes.example_12_5(), sketch=True)
w""", "answer = w.answer()\nprint(answer)\nprint('graded:', w.model.grade()['points'][0]['ok'])")


def test_cor_sketch_is_captured_as_an_answer(lab, page, screenshots):
    open_and_run(page, lab, lab.write_notebook("cor_sketch.ipynb", *SKETCH_CELLS))
    model = CoRModel.from_scene(scenes.example_12_5())
    view = CoRView(model, reveal=False)
    # the library's answer is hidden: no shading although the regions are not empty
    (plus, minus), _ = wait_for_shading(page, view, screenshots, "sketch_0_empty")
    assert plus < ABSENT and minus < ABSENT and not model.plus.empty
    # the student claims the '+' CoR at the corner (0, 0.5) with mode SrBSr, clicking a little off it
    page.locator(".widget-text", has_text="mode").first.locator("input").fill("SrBSr")
    click_data_point(page, view, (0.03, 0.48))   # snapped onto the crossing of normals 1 and 3
    wait_until(lambda: "+ at (0.00, 0.50) SrBSr" in text_of(page, "grasping-sketch"), what="the sketch list")
    page.locator(".grasping-widget").first.screenshot(path=str(screenshots / "browser_sketch_1_placed.png"))
    run_cell(page, 1)
    output = page.locator(".jp-Cell").nth(1).locator(".jp-OutputArea")
    wait_until(lambda: "graded: True" in output.inner_text(), what="the answer cell's output")
    assert "{'point': [0.0, 0.5], 'sign': '+', 'mode': 'SrBSr'}" in output.inner_text()
    assert output.locator("img").count() == 1   # answer() left a picture of the sketch in the output
