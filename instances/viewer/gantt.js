// gantt.js: one row per robot on the shared time axis: travel out, pick, travel back, waiting
// outside for a drop slot, drop (MODEL.md "A trip"); idle time is the bare row. The bars are
// drawn once into an offscreen canvas; a frame only copies it and draws the cursor.
"use strict";

const Gantt = (() => {
  const LABEL_WIDTH = 44, AXIS_HEIGHT = 18, RIGHT_PAD = 12;

  // Rows fill `heightPx` (between 4 and 16 px each); the time axis spans [0, horizon].
  function makeLayout(robotCount, horizon, widthPx, heightPx) {
    const rowHeight = Math.max(4, Math.min(16, Math.floor((heightPx - AXIS_HEIGHT) / Math.max(1, robotCount))));
    const x0 = LABEL_WIDTH;
    const pps = (widthPx - LABEL_WIDTH - RIGHT_PAD) / Math.max(horizon, 1e-9);
    return { x0, pps, rowHeight, width: widthPx, height: rowHeight * robotCount + AXIS_HEIGHT, horizon,
             rows: Array.from({ length: robotCount }, (_, r) => ({ robot: r, top: r * rowHeight, bottom: (r + 1) * rowHeight })) };
  }

  // A tick step of 1, 2 or 5 times a power of ten giving about eight ticks.
  function tickStep(horizon) {
    const raw = horizon / 8, p = Math.pow(10, Math.floor(Math.log10(Math.max(raw, 1e-9))));
    return [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw);
  }

  function drawStatic(robots, layout) {
    const canvas = document.createElement("canvas");
    canvas.width = layout.width;
    canvas.height = layout.height;
    const ctx = canvas.getContext("2d");
    ctx.fillStyle = Colours.page;
    ctx.fillRect(0, 0, layout.width, layout.height);
    const right = layout.x0 + layout.horizon * layout.pps;
    robots.forEach((robot, r) => {
      const row = layout.rows[r];
      ctx.fillStyle = r % 2 ? Colours.ganttStripe : Colours.ganttRow;
      ctx.fillRect(layout.x0, row.top, right - layout.x0, layout.rowHeight);
      ctx.fillStyle = Colours.robot(r);
      ctx.fillRect(2, row.top + 1, 8, Math.max(2, layout.rowHeight - 2));
      if (layout.rowHeight >= 9) {
        ctx.fillStyle = "#111111";
        ctx.font = Math.min(11, layout.rowHeight - 1) + "px sans-serif";
        ctx.textAlign = "left";
        ctx.textBaseline = "middle";
        ctx.fillText("r" + r, 13, (row.top + row.bottom) / 2);
      }
      for (const [a, b, phase] of Timeline.phases(robot)) {
        ctx.fillStyle = Colours.phases[phase];
        const xa = layout.x0 + a * layout.pps, xb = layout.x0 + b * layout.pps;
        // at least one pixel wide: a short pick must not vanish at n = 2000
        ctx.fillRect(xa, row.top + 1, Math.max(1, xb - xa), Math.max(1, layout.rowHeight - 2));
      }
    });
    const axisY = layout.rows.length * layout.rowHeight;
    ctx.strokeStyle = "#555555";
    ctx.fillStyle = "#333333";
    ctx.lineWidth = 1;
    ctx.font = "10px sans-serif";
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    const step = tickStep(layout.horizon);
    for (let t = 0; t <= layout.horizon + 1e-9; t += step) {
      const x = Math.round(layout.x0 + t * layout.pps) + 0.5;
      ctx.beginPath();
      ctx.moveTo(x, axisY);
      ctx.lineTo(x, axisY + 4);
      ctx.stroke();
      ctx.fillText(String(Math.round(t * 100) / 100), x, axisY + 5);
    }
    return canvas;
  }

  function draw(ctx, staticLayer, layout, t) {
    ctx.drawImage(staticLayer, 0, 0);
    const x = Math.round(layout.x0 + t * layout.pps) + 0.5;
    ctx.strokeStyle = Colours.cursor;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(x, 0);
    ctx.lineTo(x, layout.rows.length * layout.rowHeight);
    ctx.stroke();
  }

  return { makeLayout, drawStatic, draw };
})();
