// timeline.js: where every robot is, and what it does, at time t (MODEL.md "Motion", "A trip",
// "Inside and outside"). A robot is inside from a trip's first `path` waypoint to its last
// `return` waypoint and moves linearly between timed waypoints; otherwise it is outside at the
// exit it last returned to (at the start: exit i mod E), waiting for a drop slot, dropping, or idle.
// Lookups are binary searches (trips by departure, waypoints by time), so a frame costs
// O(k log m) however dense an executed plan's waypoints are.
"use strict";

const Timeline = (() => {
  // First index i with values[i] > t (values ascending), in [0, values.length].
  function upperBound(values, t) {
    let lo = 0, hi = values.length;
    while (lo < hi) {
      const mid = (lo + hi) >>> 1;
      if (values[mid] > t) hi = mid; else lo = mid + 1;
    }
    return lo;
  }

  // One trip as flat typed arrays: path then return, so the pick (path end .. lift) is the
  // segment between the two grasp-point waypoints.
  function flattenTrip(trip) {
    const points = trip.path.concat(trip.ret);
    const t = new Float64Array(points.length), x = new Float64Array(points.length),
          y = new Float64Array(points.length);
    points.forEach((p, i) => { x[i] = p[0]; y[i] = p[1]; t[i] = p[2]; });
    return {
      robot: trip.robot, object: trip.object, exit: trip.exit, t, x, y,
      depart: t[0], arrive: trip.path[trip.path.length - 1][2], lift: trip.lift,
      home: t[t.length - 1], dropStart: trip.drop[0], dropEnd: trip.drop[1],
    };
  }

  // Per robot: its trips sorted by departure. `exitCount` gives the start exit i mod E.
  function build(plan, exitCount) {
    const robots = [];
    for (let r = 0; r < plan.robots; ++r) robots.push({ id: r, startExit: r % exitCount, trips: [], departs: null });
    for (const trip of plan.trips) {
      if (trip.robot < 0 || trip.robot >= plan.robots) continue;
      robots[trip.robot].trips.push(flattenTrip(trip));
    }
    for (const robot of robots) {
      robot.trips.sort((a, b) => a.depart - b.depart);
      robot.departs = Float64Array.from(robot.trips, (trip) => trip.depart);
    }
    return robots;
  }

  // Position along a flattened trip at t (clamped to its ends), and the index of the last
  // waypoint reached, for drawing the trail.
  function positionOnTrip(trip, t) {
    const i = upperBound(trip.t, t);
    if (i === 0) return { x: trip.x[0], y: trip.y[0], reached: 0 };
    if (i >= trip.t.length) { const j = trip.t.length - 1; return { x: trip.x[j], y: trip.y[j], reached: j }; }
    const t0 = trip.t[i - 1], t1 = trip.t[i];
    const s = t1 > t0 ? (t - t0) / (t1 - t0) : 1;
    return { x: trip.x[i - 1] + s * (trip.x[i] - trip.x[i - 1]),
             y: trip.y[i - 1] + s * (trip.y[i] - trip.y[i - 1]), reached: i - 1 };
  }

  // phase: "out" | "pick" | "back" (inside), "wait" | "drop" | "idle" (outside).
  function robotState(robot, t) {
    const k = upperBound(robot.departs, t) - 1;
    if (k < 0) return { inside: false, phase: "idle", exit: robot.startExit, trip: null };
    const trip = robot.trips[k];
    if (t <= trip.home) {
      const p = positionOnTrip(trip, t);
      const phase = t < trip.arrive ? "out" : t < trip.lift ? "pick" : "back";
      return { inside: true, phase, exit: trip.exit, trip, x: p.x, y: p.y, reached: p.reached };
    }
    const phase = t < trip.dropStart ? "wait" : t < trip.dropEnd ? "drop" : "idle";
    return { inside: false, phase, exit: trip.exit, trip };
  }

  // The phases of one robot as [start, end, phase] intervals, for the Gantt chart.
  function phases(robot) {
    const out = [];
    for (const trip of robot.trips) {
      out.push([trip.depart, trip.arrive, "out"], [trip.arrive, trip.lift, "pick"],
               [trip.lift, trip.home, "back"], [trip.home, trip.dropStart, "wait"],
               [trip.dropStart, trip.dropEnd, "drop"]);
    }
    return out.filter((p) => p[1] > p[0]);
  }

  // Every instant at which some robot changes phase, ascending and unique (for stepping).
  function eventTimes(robotLists) {
    const all = [0];
    for (const robots of robotLists)
      for (const robot of robots)
        for (const trip of robot.trips)
          all.push(trip.depart, trip.arrive, trip.lift, trip.home, trip.dropStart, trip.dropEnd);
    all.sort((a, b) => a - b);
    return Float64Array.from(all.filter((t, i) => i === 0 || t > all[i - 1]));
  }

  return { upperBound, build, robotState, phases, eventTimes };
})();
