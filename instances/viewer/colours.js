// colours.js: the viewer's fixed colours. They are exact sRGB values (no alpha) so that a test
// can find a robot by the colour of the pixel at its centre; mrcr-layout (see app.js) publishes them.
"use strict";

const Colours = (() => {
  // Okabe-Ito (readable with colour blindness) for the first eight robots, then Kelly's
  // contrasting colours; robot i uses robots[i mod 20] and always carries its id beside it.
  const robots = ["#0072b2", "#e69f00", "#009e73", "#cc79a7", "#56b4e9", "#d55e00", "#f0e442", "#222222",
                  "#875692", "#be0032", "#8db600", "#604e97", "#f38400", "#882d17", "#a1caf1", "#2b3d26",
                  "#e68fac", "#008856", "#dcd300", "#654522"];
  return {
    robots,
    robot: (i) => robots[i % robots.length],
    background: "#ffffff",      // the room's floor
    page: "#eef0f3",            // outside the room (where robots queue)
    wall: "#333333",
    object: "#d8c8a8",
    objectEdge: "#6b5a3a",
    obstacle: "#5f6b78",
    exit: "#2e8b57",
    phases: { out: "#4e79a7", pick: "#f28e2b", back: "#59a14f", wait: "#b07aa1", drop: "#e15759" },
    phaseNames: { out: "travel out", pick: "pick", back: "travel back", wait: "waiting outside", drop: "drop" },
    ganttRow: "#ffffff",
    ganttStripe: "#f4f5f7",
    cursor: "#000000",
  };
})();
