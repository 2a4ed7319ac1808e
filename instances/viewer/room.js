// room.js: one plan's room at time t on a canvas: walls with exit gaps, homes, static obstacles,
// present objects, robots inside (disc, id, trail of the current trip, carried object under the
// disc), and outside each exit its queue (MODEL.md "Inside and outside"): dropping robots first
// (thick ring), then those waiting for a slot (dashed ring), then idle ones (faded).
"use strict";

const Room = (() => {
  const QUEUE_COLUMNS = 5;

  // World metres to canvas pixels: X = ox + x * s, Y = oy - y * s (y points up in the model).
  function makeMapping(instance, maxRobots, widthPx, heightPx) {
    const slot = 2.4 * instance.radius;
    const rows = Math.ceil(maxRobots / QUEUE_COLUMNS);
    // room outside the walls for the queues, plus a little for labels
    const margin = slot * (rows + 0.5) + instance.radius;
    const s = Math.min(widthPx / (instance.width + 2 * margin), heightPx / (instance.height + 2 * margin));
    const ox = Math.round(margin * s), oy = Math.round((instance.height + margin) * s);
    return { s, ox, oy, slot, width: Math.ceil((instance.width + 2 * margin) * s),
             height: Math.ceil((instance.height + 2 * margin) * s) };
  }

  // Outward normal and wall tangent of an exit's side.
  function sideFrame(side) {
    switch (side) {
      case "south": return { n: [0, -1], t: [1, 0] };
      case "north": return { n: [0, 1], t: [1, 0] };
      case "west": return { n: [-1, 0], t: [0, 1] };
      default: return { n: [1, 0], t: [0, 1] };
    }
  }

  // Queue slot j outside exit e, in world metres.
  function queueSlot(instance, map, exit, j, columns) {
    const f = sideFrame(exit.side);
    const col = j % columns, row = Math.floor(j / columns);
    const out = map.slot * (row + 0.5) + instance.radius * 0.5;
    // columns fill from the gap's centre outwards: 0, +1, -1, +2, -2
    const along = (col === 0 ? 0 : col % 2 ? (col + 1) / 2 : -col / 2) * map.slot;
    return [exit.centre[0] + f.n[0] * out + f.t[0] * along, exit.centre[1] + f.n[1] * out + f.t[1] * along];
  }

  function polygon(ctx, map, corners) {
    ctx.beginPath();
    corners.forEach((c, i) => {
      const X = map.ox + c[0] * map.s, Y = map.oy - c[1] * map.s;
      if (i === 0) ctx.moveTo(X, Y); else ctx.lineTo(X, Y);
    });
    ctx.closePath();
  }

  // An object's corners moved so that its centre is at (x, y) (carried objects ride along).
  function movedCorners(object, x, y) {
    return object.corners.map((c) => [c[0] - object.center[0] + x, c[1] - object.center[1] + y]);
  }

  function drawWalls(ctx, map, instance) {
    ctx.strokeStyle = Colours.wall;
    ctx.lineWidth = Math.max(2, 0.06 * map.s);
    ctx.lineCap = "butt";
    const W = instance.width, H = instance.height;
    // each wall: the fixed coordinate (y for south/north, x for west/east); the gaps are exits
    const walls = { south: 0, north: H, west: 0, east: W };
    for (const [side, level] of Object.entries(walls)) {
      const horizontal = side === "south" || side === "north";
      const length = horizontal ? W : H;
      const gaps = instance.exits.filter((e) => e.side === side)
        .map((e) => [e.offset - e.width / 2, e.offset + e.width / 2]).sort((p, q) => p[0] - q[0]);
      gaps.push([length, length]);
      let from = 0;
      for (const [lo, hi] of gaps) {
        if (lo > from) {
          const p = (u) => horizontal ? [u, level] : [level, u];
          const [x0, y0] = p(from), [x1, y1] = p(lo);
          ctx.beginPath();
          ctx.moveTo(map.ox + x0 * map.s, map.oy - y0 * map.s);
          ctx.lineTo(map.ox + x1 * map.s, map.oy - y1 * map.s);
          ctx.stroke();
        }
        from = Math.max(from, hi);
      }
    }
    instance.exits.forEach((exit, e) => {
      ctx.beginPath();
      ctx.setLineDash([4, 3]);
      ctx.strokeStyle = Colours.exit;
      ctx.lineWidth = 1;
      ctx.arc(map.ox + exit.home[0] * map.s, map.oy - exit.home[1] * map.s, instance.radius * map.s, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
      // inside the room beside the home: outside, the queue would cover it
      const f = sideFrame(exit.side);
      const lx = exit.home[0] + f.t[0] * (instance.radius + 0.05) - f.n[0] * instance.radius;
      const ly = exit.home[1] + f.t[1] * (instance.radius + 0.05) - f.n[1] * instance.radius;
      ctx.fillStyle = Colours.exit;
      ctx.font = "11px sans-serif";
      ctx.textAlign = "left";
      ctx.textBaseline = "middle";
      ctx.fillText("exit " + e, map.ox + lx * map.s, map.oy - ly * map.s);
    });
  }

  function drawCarried(ctx, map, carried, x, y) {
    ctx.fillStyle = Colours.object;
    ctx.strokeStyle = Colours.objectEdge;
    ctx.lineWidth = 1;
    polygon(ctx, map, movedCorners(carried, x, y));
    ctx.fill();
    ctx.stroke();
  }

  function drawRobot(ctx, map, instance, robotId, x, y, style) {
    const X = map.ox + x * map.s, Y = map.oy - y * map.s, R = instance.radius * map.s;
    ctx.globalAlpha = style === "idle" ? 0.45 : 1;
    ctx.beginPath();
    ctx.arc(X, Y, R, 0, 2 * Math.PI);
    ctx.fillStyle = Colours.robot(robotId);
    ctx.fill();
    ctx.globalAlpha = 1;
    if (style === "drop" || style === "wait") {
      ctx.setLineDash(style === "wait" ? [3, 2] : []);
      ctx.lineWidth = style === "drop" ? 2.5 : 1.5;
      ctx.strokeStyle = "#000000";
      ctx.beginPath();
      ctx.arc(X, Y, R + 2, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }

  // Ids beside the discs (upper right); drawn before the discs so that a disc is never covered.
  function drawLabel(ctx, map, instance, robotId, x, y) {
    const X = map.ox + x * map.s, Y = map.oy - y * map.s, R = instance.radius * map.s;
    ctx.font = "bold 11px sans-serif";
    ctx.textAlign = "left";
    ctx.textBaseline = "bottom";
    ctx.lineWidth = 3;
    ctx.strokeStyle = "rgba(255,255,255,0.85)";
    ctx.strokeText(String(robotId), X + 0.75 * R, Y - 0.75 * R);
    ctx.fillStyle = "#111111";
    ctx.fillText(String(robotId), X + 0.75 * R, Y - 0.75 * R);
  }

  function drawTrail(ctx, map, robotId, state) {
    const trip = state.trip;
    ctx.beginPath();
    ctx.moveTo(map.ox + trip.x[0] * map.s, map.oy - trip.y[0] * map.s);
    for (let i = 1; i <= state.reached; ++i) ctx.lineTo(map.ox + trip.x[i] * map.s, map.oy - trip.y[i] * map.s);
    ctx.lineTo(map.ox + state.x * map.s, map.oy - state.y * map.s);
    ctx.strokeStyle = Colours.robot(robotId);
    ctx.globalAlpha = 0.45;
    ctx.lineWidth = 2;
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  // scene: {instance, robots (Timeline.build), objectsByLift (indices sorted by lift),
  // lifts (ascending lift times), map}. Returns the queues for the status line.
  function draw(ctx, scene, t) {
    const { instance, map } = scene;
    ctx.fillStyle = Colours.page;
    ctx.fillRect(0, 0, map.width, map.height);
    ctx.fillStyle = Colours.background;
    ctx.fillRect(map.ox, map.oy - instance.height * map.s, instance.width * map.s, instance.height * map.s);

    ctx.fillStyle = Colours.obstacle;
    for (const o of instance.obstacles) { polygon(ctx, map, o.corners); ctx.fill(); }

    ctx.fillStyle = Colours.object;
    ctx.strokeStyle = Colours.objectEdge;
    ctx.lineWidth = 1;
    for (let i = Timeline.upperBound(scene.lifts, t); i < scene.lifts.length; ++i) {
      polygon(ctx, map, instance.objects[scene.objectsByLift[i]].corners);
      ctx.fill();
      ctx.stroke();
    }
    drawWalls(ctx, map, instance);

    const states = scene.robots.map((robot) => Timeline.robotState(robot, t));
    const queues = instance.exits.map(() => ({ drop: [], wait: [], idle: [] }));
    states.forEach((st, r) => { if (!st.inside) queues[st.exit][st.phase].push(r); });
    const placed = [];  // [robot, x, y, style, carried]
    states.forEach((st, r) => {
      if (!st.inside) return;
      drawTrail(ctx, map, r, st);
      const carried = st.phase === "back" ? instance.objects[st.trip.object] : null;
      placed.push([r, st.x, st.y, st.phase, carried]);
    });
    const columns = Math.min(QUEUE_COLUMNS, Math.max(1, scene.robots.length));
    queues.forEach((q, e) => {
      [...q.drop, ...q.wait, ...q.idle].forEach((r, j) => {
        const [x, y] = queueSlot(instance, map, instance.exits[e], j, columns);
        const st = states[r];
        const carried = st.phase === "wait" || st.phase === "drop" ? instance.objects[st.trip.object] : null;
        placed.push([r, x, y, st.phase, carried]);
      });
    });
    // Carried objects, then ids, then discs: no disc is ever covered by another robot's things.
    for (const [, x, y, , carried] of placed) if (carried) drawCarried(ctx, map, carried, x, y);
    for (const [r, x, y] of placed) drawLabel(ctx, map, instance, r, x, y);
    for (const [r, x, y, style] of placed) drawRobot(ctx, map, instance, r, x, y, style);
    // The carried object's outline over its robot (a small one would hide under the disc); an
    // outline leaves the disc's centre in the robot's colour.
    ctx.strokeStyle = Colours.objectEdge;
    ctx.lineWidth = 1.5;
    for (const [, x, y, , carried] of placed) {
      if (!carried) continue;
      polygon(ctx, map, movedCorners(carried, x, y));
      ctx.stroke();
    }
    return queues;
  }

  return { makeMapping, draw };
})();
