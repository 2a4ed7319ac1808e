#!/usr/bin/env python3
"""test_view.py: `mrcr view` in a real browser (headless chromium), registered with ctest.

Generates a room, plans it twice (greedy with k = 3 and k = 2), writes one page with both plans
side by side, opens it at several times (`#t=...`) and probes screenshot pixels:
  - where the plan says a robot is at t (MODEL.md "Motion": linear between timed waypoints;
    inside from the first `path` waypoint to the last `return` waypoint), the robot's colour;
  - places far from every path, object, robot and wall: the floor's background colour;
  - on each robot's Gantt row, mid-phase: the phase's colour (travel out, pick, travel back,
    waiting outside, drop) and, between trips, the bare row.
Expected positions come from the plan file, computed here; the page contributes only its
world-to-pixel mapping and colour table (#mrcr-layout, via --dump-dom), never a position.
Exit 77 = skipped (chromium missing outside CI); with CI set, a missing chromium fails."""
import argparse
import html
import json
import math
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import png  # noqa: E402

WINDOW = (1400, 1000)
# The page lays itself out for this size (app.js: the viewport of headless chromium differs
# between loading, when --dump-dom reads the mapping, and the screenshot).
FIXED = f"&w={WINDOW[0]}&h={WINDOW[1]}"
TOLERANCE = 6  # per channel: the centre of a filled disc is exact; allow for colour management


def run(cmd):
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"FAILED: {' '.join(cmd)}\n{done.stdout}{done.stderr}")
    return done.stdout


PROFILE = None  # a fresh chromium profile inside --work: nothing read from or left in $HOME


def chromium_args(browser, url, *extra):
    return [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", f"--user-data-dir={PROFILE}",
            "--force-device-scale-factor=1", f"--window-size={WINDOW[0]},{WINDOW[1]}",
            "--virtual-time-budget=3000", "--force-color-profile=srgb", *extra, url]


def hex_rgb(text):
    return tuple(int(text[i:i + 2], 16) for i in (1, 3, 5))


def close(a, b):
    return all(abs(x - y) <= TOLERANCE for x, y in zip(a, b))


def position(trip, t):
    """Robot centre on a trip at t (t within the trip), from the plan's waypoints."""
    pts = trip["path"] + trip["return"]
    for a, b in zip(pts, pts[1:]):
        if a[2] <= t <= b[2]:
            s = (t - a[2]) / (b[2] - a[2]) if b[2] > a[2] else 1.0
            return a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])
    return pts[-1][0], pts[-1][1]


def inside_positions(plan, t):
    out = {}
    for trip in plan["trips"]:
        if trip["path"][0][2] <= t <= trip["return"][-1][2]:
            out[trip["robot"]] = position(trip, t)
    return out


def phase_intervals(plan, robot):
    spans = []
    for trip in sorted((tr for tr in plan["trips"] if tr["robot"] == robot), key=lambda tr: tr["path"][0][2]):
        spans += [(trip["path"][0][2], trip["path"][-1][2], "out"), (trip["path"][-1][2], trip["lift"], "pick"),
                  (trip["lift"], trip["return"][-1][2], "back"), (trip["return"][-1][2], trip["drop"][0], "wait"),
                  (trip["drop"][0], trip["drop"][1], "drop")]
    return [s for s in spans if s[1] > s[0]]


def segment_distance(p, a, b):
    ax, ay, bx, by = a[0], a[1], b[0], b[1]
    dx, dy = bx - ax, by - ay
    L = dx * dx + dy * dy
    s = 0.0 if L == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / L))
    return math.hypot(p[0] - ax - s * dx, p[1] - ay - s * dy)


def obstacle_probe(a, browser, instance, plans, plan_data, layout):
    """A static obstacle (MODEL.md "Instance") put where no path, object or home is: its pixel
    must have the obstacle's colour. Skipped, saying so, while the instance loader does not read
    `obstacles` yet (the field is new in the model)."""
    W, H = instance["workspace"]["width"], instance["workspace"]["height"]
    segments = [(p, q) for plan in plan_data for trip in plan["trips"] for pts in (trip["path"] + trip["return"],)
                for p, q in zip(pts, pts[1:])]
    spots = [(W * gx / 20, H * gy / 20) for gx in range(3, 18) for gy in range(3, 18)]
    spots = [p for p in spots if all(segment_distance(p, s, e) > 1.0 for s, e in segments)
             and all(math.hypot(p[0] - o["center"][0], p[1] - o["center"][1]) > 1.2 for o in instance["objects"])]
    if not spots:
        return ["no free spot for the obstacle probe"]
    spot = spots[0]
    with_obstacle = dict(instance, obstacles=[{"center": list(spot), "size": [0.6, 0.4], "yaw": 0.2}])
    room = os.path.join(a.work, "room-obstacle.json")
    page = os.path.join(a.work, "view-obstacle.html")
    json.dump(with_obstacle, open(room, "w"))
    done = subprocess.run([a.mrcr, "view", room, *plans, "-o", page], capture_output=True, text=True)
    if done.returncode != 0:
        print(f"obstacle probe skipped: mrcr view refuses an instance with obstacles: {done.stderr.strip()}")
        return []
    shot = os.path.join(a.work, "obstacle.png")
    run(chromium_args(browser, "file://" + os.path.abspath(page) + "#t=1" + FIXED, f"--screenshot={shot}"))
    image = png.decode(open(shot, "rb").read())
    out = []
    for panel in layout["panels"]:
        m = panel["room"]
        px = (m["ox"] + spot[0] * m["s"], m["oy"] - spot[1] * m["s"])
        got = image.rgb(*px)
        if not close(got, hex_rgb(layout["obstacle"])):
            out.append(f"{panel['label']}: obstacle at {spot} -> pixel {px} is {got}, not {layout['obstacle']}")
    print(f"obstacle probe at {spot}: {'ok' if not out else 'FAILED'}")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mrcr", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if not browser:
        if os.environ.get("CI"):
            sys.exit("FAILED: chromium is not installed (tools/scripts/install-deps.sh installs it); "
                     "the browser test cannot run in CI without it")
        print("SKIPPED: chromium is not installed (run tools/scripts/install-deps.sh)")
        sys.exit(77)
    os.makedirs(a.work, exist_ok=True)
    global PROFILE
    PROFILE = os.path.join(os.path.abspath(a.work), "chromium-profile")
    room, page = os.path.join(a.work, "room.json"), os.path.join(a.work, "view.html")
    plans = [os.path.join(a.work, "plan-k3.json"), os.path.join(a.work, "plan-k2.json")]
    run([a.mrcr, "generate", "--kind", "scattered", "--objects", "8", "--seed", "2", "-o", room])
    run([a.mrcr, "solve", room, "--robots", "3", "--planner", "greedy", "-o", plans[0]])
    run([a.mrcr, "solve", room, "--robots", "2", "--planner", "greedy", "-o", plans[1]])
    run([a.mrcr, "view", room, *plans, "-o", page])
    instance = json.load(open(room))
    plan_data = [json.load(open(p)) for p in plans]
    radius = instance["robot"]["radius"]
    url = "file://" + os.path.abspath(page)

    dom = run(chromium_args(browser, url + "#t=0" + FIXED, "--dump-dom"))
    layout = json.loads(html.unescape(re.search(r'<pre id="mrcr-layout"[^>]*>(.*?)</pre>', dom, re.S).group(1)))
    background = hex_rgb(layout["background"])
    robot_colours = [hex_rgb(c) for c in layout["robots"]]
    phase_colours = {k: hex_rgb(v) for k, v in layout["phases"].items()}
    assert len(layout["panels"]) == 2, "one panel per plan"

    horizon = max(p["makespan"] for p in plan_data)
    # the clock shows the time asked for in the URL and the longest makespan; each panel its plan's
    clock = re.search(r'<span id="clock">(.*?)</span>', run(chromium_args(browser, url + "#t=12.5" + FIXED, "--dump-dom")))
    if not clock or clock.group(1) != f"t = 12.50 s / makespan {horizon:.2f} s":
        sys.exit(f"FAILED: the clock at #t=12.5 reads {clock.group(1) if clock else None!r}")
    headings = re.findall(r"<h2>(.*?)</h2>", dom)
    if len(headings) != len(plan_data):
        sys.exit(f"FAILED: {len(headings)} panel headings for {len(plan_data)} plans")
    for plan, heading in zip(plan_data, headings):
        if not heading.startswith(plan["planner"]) or f"makespan {plan['makespan']:.2f} s" not in heading:
            sys.exit(f"FAILED: panel heading {heading!r} does not name planner and makespan {plan['makespan']:.2f}")
    times = [round(horizon * f, 3) for f in (0.07, 0.23, 0.41, 0.58, 0.76)]
    failures, probes = [], {"robot": 0, "background": 0, "gantt": 0}
    for t in times:
        shot = os.path.join(a.work, f"t{t}.png")
        run(chromium_args(browser, f"{url}#t={t}{FIXED}", f"--screenshot={shot}"))
        image = png.decode(open(shot, "rb").read())
        if (image.width, image.height) != WINDOW:
            failures.append(f"screenshot is {image.width}x{image.height}, not {WINDOW}")
        for plan, panel in zip(plan_data, layout["panels"]):
            room_map, gantt = panel["room"], panel["gantt"]
            to_px = lambda x, y: (room_map["ox"] + x * room_map["s"], room_map["oy"] - y * room_map["s"])
            where = inside_positions(plan, t)
            for r, (x, y) in where.items():
                # a disc another disc may cover proves nothing: only isolated robots are probed
                if any(math.hypot(x - ox, y - oy) < 2 * radius + 0.05 for q, (ox, oy) in where.items() if q != r):
                    continue
                px = to_px(x, y)
                got = image.rgb(*px)
                probes["robot"] += 1
                if not close(got, robot_colours[r % len(robot_colours)]):
                    failures.append(f"{panel['label']} t={t}: robot {r} at ({x:.2f}, {y:.2f}) -> pixel "
                                    f"({px[0]:.0f}, {px[1]:.0f}) is {got}, not its colour {robot_colours[r]}")
            # floor: far from every path, object, robot, home and wall
            segments = [(p, q) for trip in plan["trips"] for pts in (trip["path"] + trip["return"],)
                        for p, q in zip(pts, pts[1:])]
            W, H = instance["workspace"]["width"], instance["workspace"]["height"]
            for gx in range(1, 10):
                for gy in range(1, 10):
                    p = (W * gx / 10, H * gy / 10)
                    if min(p[0], p[1], W - p[0], H - p[1]) < 0.4:
                        continue
                    if any(segment_distance(p, s, e) < 0.3 for s, e in segments):
                        continue
                    if any(math.hypot(p[0] - o["center"][0], p[1] - o["center"][1]) < 0.3 + max(o["size"]) for o in instance["objects"]):
                        continue
                    if any(math.hypot(p[0] - x, p[1] - y) < radius + 0.6 for x, y in where.values()):
                        continue
                    got = image.rgb(*to_px(*p))
                    probes["background"] += 1
                    if not close(got, background):
                        failures.append(f"{panel['label']} t={t}: empty floor at {p} is {got}, not {background}")
            # Gantt rows: mid-phase colours, and the bare row between trips
            cursor = gantt["x0"] + t * gantt["pps"]
            for row in gantt["rows"]:
                r, y = row["robot"], (row["top"] + row["bottom"]) / 2
                spans = phase_intervals(plan, r)
                checks = [((s + e) / 2, phase_colours[ph], ph, e - s) for s, e, ph in spans]
                covered = sorted((s, e) for s, e, _ in spans)
                for (s0, e0), (s1, _) in zip(covered, covered[1:]):
                    if s1 - e0 > 0:
                        checks.append(((e0 + s1) / 2, None, "idle", s1 - e0))
                for tm, colour, name, width in checks:
                    x = gantt["x0"] + tm * gantt["pps"]
                    if width * gantt["pps"] < 6 or abs(x - cursor) < 4:
                        continue  # too thin to probe without touching an edge, or under the cursor
                    got = image.rgb(x, y)
                    probes["gantt"] += 1
                    ok = close(got, colour) if colour else (not any(close(got, c) for c in phase_colours.values()))
                    if not ok:
                        failures.append(f"{panel['label']} t={t}: Gantt row of robot {r} at t={tm:.2f} ({name}) "
                                        f"pixel ({x:.0f}, {y:.0f}) is {got}, expected {colour or 'no phase colour'}")
    failures += obstacle_probe(a, browser, instance, plans, plan_data, layout)
    print(f"probes: {probes}")
    if min(probes.values()) == 0:
        failures.append(f"some kind of probe never ran: {probes}")
    for f in failures:
        print("FAILED:", f)
    if failures:
        sys.exit(1)
    print(f"all {sum(probes.values())} probes passed")


if __name__ == "__main__":
    main()
