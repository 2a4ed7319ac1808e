// app.js: the viewer page. Reads the data `mrcr view` inlined (#mrcr-data), lays out one panel
// per plan side by side (room above, Gantt chart below, all on one time axis), and drives them
// from one clock: slider, play/pause, speed, previous/next event. `#t=42.5` opens at 42.5 s;
// `#bench=N` draws N frames at spread times and writes the mean frame time into #mrcr-bench;
// `#w=1400&h=1000` lays the page out for that size whatever the window is (a headless browser's
// viewport changes between loading and its screenshot: a fixed size keeps the published mapping
// true for the picture).
// #mrcr-layout receives the world-to-pixel mapping of every panel in page pixels, so that a test
// can compute where a robot must appear without running this code:
//   room:  X = ox + x * s,  Y = oy - y * s              (x, y in metres)
//   gantt: X = x0 + t * pps, row r spans Y in [top, bottom)   (t in seconds)
"use strict";

(() => {
  const data = JSON.parse(document.getElementById("mrcr-data").textContent);
  const instance = data.instance;
  const panelsEl = document.getElementById("panels");
  const slider = document.getElementById("time");
  const clock = document.getElementById("clock");
  const playButton = document.getElementById("play");
  const speedSelect = document.getElementById("speed");

  const horizon = Math.max(1e-9, ...data.plans.map((p) => p.makespan));
  const maxRobots = Math.max(1, ...data.plans.map((p) => p.robots));

  const panels = data.plans.map((plan) => {
    const robots = Timeline.build(plan, instance.exits.length);
    const liftOf = new Array(instance.objects.length).fill(Infinity);
    for (const trip of plan.trips) liftOf[trip.object] = Math.min(liftOf[trip.object], trip.lift);
    const objectsByLift = instance.objects.map((_, i) => i).sort((a, b) => liftOf[a] - liftOf[b]);
    const lifts = Float64Array.from(objectsByLift, (i) => liftOf[i]);
    const el = document.createElement("section");
    el.className = "panel";
    for (const [tag, cls] of [["h2", ""], ["canvas", "room"], ["div", "queues"], ["canvas", "gantt"]]) {
      const child = document.createElement(tag);
      if (cls) child.className = cls;
      el.appendChild(child);
    }
    el.querySelector("h2").textContent = plan.label + " - makespan " + plan.makespan.toFixed(2) + " s, k = " +
      plan.robots + (plan.separated ? ", separated" : "");
    panelsEl.appendChild(el);
    return { plan, robots, objectsByLift, lifts, el, room: el.querySelector(".room"),
             gantt: el.querySelector(".gantt"), queues: el.querySelector(".queues") };
  });
  const events = Timeline.eventTimes(panels.map((p) => p.robots));

  // The legend of the Gantt colours, once.
  const legend = document.getElementById("legend");
  for (const [phase, name] of Object.entries(Colours.phaseNames)) {
    const item = document.createElement("span");
    const swatch = document.createElement("i");
    swatch.style.background = Colours.phases[phase];
    item.appendChild(swatch);
    item.append(" " + name);
    legend.appendChild(item);
  }

  let t = 0, playing = false, lastFrame = null;
  const startHash = new URLSearchParams(location.hash.slice(1));
  const fixedSize = startHash.has("w") && startHash.has("h") ? [Number(startHash.get("w")), Number(startHash.get("h"))] : null;
  if (fixedSize) document.body.style.width = fixedSize[0] + "px";
  const viewWidth = () => (fixedSize ? fixedSize[0] : document.documentElement.clientWidth);
  const viewHeight = () => (fixedSize ? fixedSize[1] : window.innerHeight);

  function sizeCanvas(canvas, w, h) {
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    canvas.style.width = w + "px";
    canvas.style.height = h + "px";
    const ctx = canvas.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return ctx;
  }

  function layout() {
    const gap = 16;
    const width = Math.max(240, Math.floor((viewWidth() - gap * (panels.length + 1)) / panels.length));
    const header = document.getElementById("controls").getBoundingClientRect().bottom;
    const ganttHeight = Math.min(16 * maxRobots + 18, Math.max(80, Math.floor(viewHeight() * 0.3)));
    const roomHeight = Math.max(200, viewHeight() - header - ganttHeight - 90);
    for (const p of panels) {
      p.map = Room.makeMapping(instance, maxRobots, width, roomHeight);
      p.roomCtx = sizeCanvas(p.room, p.map.width, p.map.height);
      p.ganttLayout = Gantt.makeLayout(p.plan.robots, horizon, width, ganttHeight);
      p.ganttCtx = sizeCanvas(p.gantt, p.ganttLayout.width, p.ganttLayout.height);
      p.ganttStatic = Gantt.drawStatic(p.robots, p.ganttLayout);
      p.el.style.width = width + "px";
    }
    publishLayout();
  }

  function publishLayout() {
    const page = (el) => { const r = el.getBoundingClientRect(); return [r.left + window.scrollX, r.top + window.scrollY]; };
    const out = {
      background: Colours.background, obstacle: Colours.obstacle, robots: Colours.robots, phases: Colours.phases, horizon,
      panels: panels.map((p) => {
        const [rx, ry] = page(p.room), [gx, gy] = page(p.gantt);
        return { planner: p.plan.planner, label: p.plan.label,
                 room: { ox: rx + p.map.ox, oy: ry + p.map.oy, s: p.map.s },
                 gantt: { x0: gx + p.ganttLayout.x0, pps: p.ganttLayout.pps,
                          rows: p.ganttLayout.rows.map((row) => ({ robot: row.robot, top: gy + row.top, bottom: gy + row.bottom })) } };
      }),
    };
    document.getElementById("mrcr-layout").textContent = JSON.stringify(out);
  }

  function queueText(queues) {
    const names = (list) => list.map((r) => "r" + r).join(" ");
    return queues.map((q, e) => {
      const parts = ["exit " + e + " (capacity " + instance.exits[e].capacity + "):"];
      parts.push("dropping " + (q.drop.length ? names(q.drop) : "-"));
      if (q.wait.length) parts.push("waiting " + names(q.wait));
      if (q.idle.length) parts.push("idle " + names(q.idle));
      return parts.join(" ");
    }).join(" | ");
  }

  function render() {
    for (const p of panels) {
      const queues = Room.draw(p.roomCtx, { instance, robots: p.robots, objectsByLift: p.objectsByLift, lifts: p.lifts, map: p.map }, t);
      Gantt.draw(p.ganttCtx, p.ganttStatic, p.ganttLayout, t);
      p.queues.textContent = queueText(queues);
    }
    slider.value = String(t);
    clock.textContent = "t = " + t.toFixed(2) + " s / makespan " + horizon.toFixed(2) + " s";
  }

  function setTime(value) {
    t = Math.min(horizon, Math.max(0, Number.isFinite(value) ? value : 0));
    render();
  }

  function hashFor(time) {
    return "#t=" + time.toFixed(3) + (fixedSize ? "&w=" + fixedSize[0] + "&h=" + fixedSize[1] : "");
  }

  function step(direction) {
    const i = Timeline.upperBound(events, t);
    // events[i - 1] <= t < events[i]; "previous" skips the event we stand on
    const target = direction > 0 ? (i < events.length ? events[i] : horizon)
                                 : (events[i - 1] === t && i >= 2 ? events[i - 2] : events[Math.max(0, i - 1)]);
    playing = false;
    playButton.textContent = "play";
    setTime(target);
    history.replaceState(null, "", hashFor(t));
  }

  function frame(now) {
    if (!playing) return;
    if (lastFrame !== null) {
      const next = t + ((now - lastFrame) / 1000) * Number(speedSelect.value);
      setTime(next);
      if (next >= horizon) { playing = false; playButton.textContent = "play"; }
    }
    lastFrame = now;
    if (playing) requestAnimationFrame(frame);
  }

  playButton.addEventListener("click", () => {
    playing = !playing;
    playButton.textContent = playing ? "pause" : "play";
    if (playing) {
      if (t >= horizon) setTime(0);
      lastFrame = null;
      requestAnimationFrame(frame);
    } else {
      history.replaceState(null, "", hashFor(t));
    }
  });
  slider.addEventListener("input", () => setTime(Number(slider.value)));
  slider.addEventListener("change", () => history.replaceState(null, "", "#t=" + t.toFixed(3)));
  document.getElementById("prev").addEventListener("click", () => step(-1));
  document.getElementById("next").addEventListener("click", () => step(1));
  window.addEventListener("keydown", (e) => {
    if (e.key === " ") { e.preventDefault(); playButton.click(); }
    else if (e.key === "ArrowRight") step(1);
    else if (e.key === "ArrowLeft") step(-1);
  });
  window.addEventListener("resize", () => { layout(); render(); });
  window.addEventListener("hashchange", () => {
    const h = new URLSearchParams(location.hash.slice(1));
    if (h.has("t")) setTime(Number(h.get("t")));
  });

  // Speeds: whole plan in about half a minute by default.
  for (const v of [0.5, 1, 2, 5, 10, 20, 50, 100, 200]) {
    const o = document.createElement("option");
    o.value = String(v);
    o.textContent = v + "x";
    speedSelect.appendChild(o);
  }
  speedSelect.value = String([0.5, 1, 2, 5, 10, 20, 50, 100, 200].find((v) => v >= horizon / 30) || 200);
  slider.max = String(horizon);
  slider.step = "any";
  document.getElementById("title").textContent = instance.name + " - " + instance.objects.length + " objects, " +
    instance.obstacles.length + " obstacles, " + instance.exits.length + " exit(s)";

  layout();
  const hash = startHash;
  setTime(hash.has("t") ? Number(hash.get("t")) : 0);

  if (hash.has("bench")) {
    const n = Math.max(1, Number(hash.get("bench")) || 100);
    const start = performance.now();
    for (let i = 0; i < n; ++i) setTime((horizon * i) / n);
    const ms = (performance.now() - start) / n;
    document.getElementById("mrcr-bench").textContent = JSON.stringify({ frames: n, mean_frame_ms: ms });
  }
})();
