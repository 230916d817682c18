// replay.js: the evaluation flight in two 3-D views with interactive plots.
// xtask/src/replay.rs inlines it into target/demo/replay.html, after the
// data (<script type="application/json" id="replay-data">). Plain browser
// JavaScript, no library, nothing loaded from anywhere.
//
// Frames (docs/ARCHITECTURE.md §1.2): world NED (x north, y east, z down,
// altitude h = -z), body FRD, ZYX Euler angles: R = Rz(psi) Ry(theta) Rx(phi)
// maps body to NED. Lengths in m, angles in rad (degrees only on screen).
//
// For tests, window.replay holds the state of the last redraw, and
// document.body.dataset.ready is "1" once the first frame is drawn.
"use strict";

(function () {
  // ------------------------------------------------------------------
  // Errors: shown on the page as well as in the console.
  // ------------------------------------------------------------------

  /** Append a message to the page's error banner. */
  function showError(message) {
    const banner = document.getElementById("error-banner");
    banner.hidden = false;
    banner.textContent += message + "\n";
  }
  window.addEventListener("error", (e) => showError("error: " + e.message));
  window.addEventListener("unhandledrejection", (e) => showError("unhandled rejection: " + e.reason));

  // ------------------------------------------------------------------
  // Data
  // ------------------------------------------------------------------

  const DATA = JSON.parse(document.getElementById("replay-data").textContent);
  const FLIGHTS = DATA.flights;
  const DEG = 180 / Math.PI;
  const COLOURS = { basic: "rgb(200, 30, 30)", enhanced: "rgb(20, 80, 200)" };
  const FALLBACK_COLOURS = ["rgb(200, 30, 30)", "rgb(20, 80, 200)", "rgb(20, 150, 60)"];

  /** A flight's colour (the PNG figures' colours: basic red, enhanced blue). */
  function colourOf(flight, i) {
    return COLOURS[flight.name] || FALLBACK_COLOURS[i % FALLBACK_COLOURS.length];
  }

  // null in the JSON is a value that was not finite: NaN, a gap in a plot
  for (const f of FLIGHTS) {
    for (const key of Object.keys(f.columns)) {
      f.columns[key] = Float64Array.from(f.columns[key], (v) => (v === null ? NaN : v));
    }
  }
  const T_END = Math.min(...FLIGHTS.map((f) => f.columns.t[f.columns.t.length - 1]));

  /** Wrap an angle [rad] into (-pi, pi]. */
  function wrap(a) {
    return a - 2 * Math.PI * Math.ceil((a - Math.PI) / (2 * Math.PI));
  }

  /** Index i of the sorted times t with t[i] <= time < t[i + 1] (clamped). */
  function bracket(t, time) {
    let lo = 0;
    let hi = t.length - 1;
    if (time <= t[0]) return 0;
    if (time >= t[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (t[mid] <= time) lo = mid;
      else hi = mid;
    }
    return lo;
  }

  /** y at `time` [s] by linear interpolation between the samples (t, y);
   *  `angle`: interpolate the wrapped difference (for psi). */
  function interp(t, y, time, angle) {
    const i = bracket(t, time);
    if (i >= t.length - 1) return y[t.length - 1];
    const a = Math.min(1, Math.max(0, (time - t[i]) / (t[i + 1] - t[i])));
    const d = angle ? wrap(y[i + 1] - y[i]) : y[i + 1] - y[i];
    return y[i] + a * d;
  }

  /** The state of a flight at `time` [s]: position (NED and altitude) [m],
   *  attitude [rad], velocity [m/s], rotor speeds [rad/s]. */
  function stateAt(flight, time) {
    const c = flight.columns;
    const v = (key) => interp(c.t, c[key], time, key === "psi");
    const s = {
      x: v("x"), y: v("y"), altitude: v("h"),
      phi: v("phi"), theta: v("theta"), psi: wrap(v("psi")),
      inclination: v("gamma"), vn: v("vn"), ve: v("ve"), vd: v("vd"),
      omega: [v("w1"), v("w2"), v("w3"), v("w4")],
    };
    s.z = -s.altitude;
    s.speed = Math.hypot(s.vn, s.ve);
    return s;
  }

  // ------------------------------------------------------------------
  // Vectors and the attitude
  // ------------------------------------------------------------------

  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const scale = (a, k) => [a[0] * k, a[1] * k, a[2] * k];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => scale(a, 1 / Math.hypot(a[0], a[1], a[2]));

  /** Body-to-NED rotation matrix (rows) R = Rz(psi) Ry(theta) Rx(phi). */
  function rotation(phi, theta, psi) {
    const [cf, sf, ct, st, cp, sp] = [Math.cos(phi), Math.sin(phi), Math.cos(theta),
      Math.sin(theta), Math.cos(psi), Math.sin(psi)];
    return [
      [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
      [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
      [-st, sf * ct, cf * ct],
    ];
  }

  /** R v. */
  function apply(R, v) {
    return [dot(R[0], v), dot(R[1], v), dot(R[2], v)];
  }

  // ------------------------------------------------------------------
  // Camera: a perspective projection of NED points onto a canvas
  // ------------------------------------------------------------------

  const FIELD_OF_VIEW = 50 / DEG; // vertical [rad]
  const NEAR = 0.05; // near plane [m]
  const DISTANCE_MIN = 0.8; // camera distance range [m]
  const DISTANCE_MAX = 600;

  // the camera both views share: it looks at its vehicle from `distance`,
  // along the bearing `azimuth` (from north towards east), `elevation` down
  const camera = { azimuth: 0, elevation: 20 / DEG, distance: 2.2 };
  {
    // default: from behind the vehicle and 40 deg to the left of its track,
    // so that the tilted disks are seen from above-behind, not edge on
    const c = FLIGHTS[0].columns;
    const n = c.t.length - 1;
    camera.azimuth = Math.atan2(c.y[n] - c.y[0], c.x[n] - c.x[0]) - 40 / DEG;
  }

  /** The camera's frame for a view of `width` x `height` CSS px centred on
   *  `target` (NED) [m]. */
  function cameraFrame(target, width, height) {
    const ce = Math.cos(camera.elevation);
    const forward = [ce * Math.cos(camera.azimuth), ce * Math.sin(camera.azimuth), Math.sin(camera.elevation)];
    const right = unit(cross(forward, [0, 0, -1]));
    const up = cross(right, forward);
    return {
      eye: sub(target, scale(forward, camera.distance)),
      forward, right, up,
      focal: 0.5 * height / Math.tan(FIELD_OF_VIEW / 2),
      cx: width / 2,
      cy: height / 2,
    };
  }

  /** A NED point in camera coordinates [right, up, depth] [m]. */
  function toCamera(cf, p) {
    const d = sub(p, cf.eye);
    return [dot(d, cf.right), dot(d, cf.up), dot(d, cf.forward)];
  }

  /** Camera coordinates (depth >= NEAR) on the screen [CSS px]. */
  function toScreen(cf, c) {
    return [cf.cx + cf.focal * c[0] / c[2], cf.cy - cf.focal * c[1] / c[2]];
  }

  /** The point where the segment from `behind` to `front` (camera
   *  coordinates, `behind` nearer than NEAR) crosses the near plane. */
  function clipNear(behind, front) {
    const s = (NEAR - behind[2]) / (front[2] - behind[2]);
    return [behind[0] + s * (front[0] - behind[0]), behind[1] + s * (front[1] - behind[1]), NEAR];
  }

  /** Add the polyline through NED `points` to the context's path, clipped
   *  at the near plane. */
  function tracePolyline(ctx, cf, points) {
    let previous = null;
    let penDown = false;
    for (const p of points) {
      const c = toCamera(cf, p);
      if (previous !== null) {
        let [a, b] = [previous, c];
        if (a[2] >= NEAR || b[2] >= NEAR) {
          if (a[2] < NEAR) { a = clipNear(a, b); penDown = false; }
          if (b[2] < NEAR) b = clipNear(b, a);
          if (!penDown) ctx.moveTo(...toScreen(cf, a));
          ctx.lineTo(...toScreen(cf, b));
          penDown = c[2] >= NEAR;
        } else {
          penDown = false;
        }
      }
      previous = c;
    }
  }

  /** Stroke one polyline through NED points. */
  function strokePolyline(ctx, cf, points, style, width, dash) {
    ctx.beginPath();
    tracePolyline(ctx, cf, points);
    ctx.strokeStyle = style;
    ctx.lineWidth = width;
    ctx.setLineDash(dash || []);
    ctx.stroke();
    ctx.setLineDash([]);
  }

  // ------------------------------------------------------------------
  // 3-D view: sky, ground, paths and the vehicle
  // ------------------------------------------------------------------

  const GRID_SPACING = 10; // ground grid [m]

  /** Sky above the horizon, ground below (the camera does not roll, so the
   *  horizon is a horizontal line). */
  function drawBackground(ctx, cf, width, height) {
    const level = [Math.cos(camera.azimuth), Math.sin(camera.azimuth), 0];
    const horizon = cf.cy - cf.focal * dot(level, cf.up) / dot(level, cf.forward);
    const y = Math.max(0, Math.min(height, horizon));
    const sky = ctx.createLinearGradient(0, 0, 0, Math.max(1, y));
    sky.addColorStop(0, "#b9d3ee");
    sky.addColorStop(1, "#eef4fa");
    ctx.fillStyle = sky;
    ctx.fillRect(0, 0, width, y);
    ctx.fillStyle = "#e4e9dc";
    ctx.fillRect(0, y, width, height - y);
  }

  /** The ground grid (altitude 0) around the vehicle's ground point. */
  function drawGrid(ctx, cf, s) {
    const half = GRID_SPACING * Math.ceil(Math.max(200, 3 * camera.distance) / GRID_SPACING);
    const n0 = GRID_SPACING * Math.round(s.x / GRID_SPACING);
    const e0 = GRID_SPACING * Math.round(s.y / GRID_SPACING);
    ctx.beginPath();
    for (let k = -half; k <= half; k += GRID_SPACING) {
      tracePolyline(ctx, cf, [[n0 + k, e0 - half, 0], [n0 + k, e0 + half, 0]]);
      tracePolyline(ctx, cf, [[n0 - half, e0 + k, 0], [n0 + half, e0 + k, 0]]);
    }
    ctx.strokeStyle = "rgba(90, 110, 80, 0.35)";
    ctx.lineWidth = 1;
    ctx.stroke();
  }

  /** A flight's path as NED points [m] from sample `from` to `to`
   *  (indices, inclusive); `ground`: its shadow at altitude 0 instead. */
  function pathPoints(flight, from, to, ground) {
    const c = flight.columns;
    const points = [];
    for (let i = from; i <= to; i++) points.push([c.x[i], c.y[i], ground ? 0 : -c.h[i]]);
    return points;
  }

  /** Both flights' paths: this view's flight solid up to now and dashed
   *  ahead, the other flight faint; the ground track in grey. */
  function drawPaths(ctx, cf, view, s, time) {
    FLIGHTS.forEach((f, i) => {
      if (f === view.flight) return;
      const all = pathPoints(f, 0, f.columns.t.length - 1, false);
      strokePolyline(ctx, cf, all, colourOf(f, i).replace("rgb", "rgba").replace(")", ", 0.3)"), 1.5);
    });
    const c = view.flight.columns;
    const now = bracket(c.t, time);
    const here = [s.x, s.y, s.z];
    const last = c.t.length - 1;
    strokePolyline(ctx, cf, pathPoints(view.flight, 0, last, true), "rgba(80, 80, 80, 0.35)", 1.5);
    strokePolyline(ctx, cf, pathPoints(view.flight, 0, now, false).concat([here]), view.colour, 2.5);
    strokePolyline(ctx, cf, [here].concat(pathPoints(view.flight, Math.min(now + 1, last), last, false)),
      view.colour, 1.5, [6, 5]);
    // the vertical from the vehicle to its ground point
    strokePolyline(ctx, cf, [here, [s.x, s.y, 0]], "rgba(80, 80, 80, 0.5)", 1, [3, 4]);
  }

  /** Rotor hubs in body axes [m] (docs/ARCHITECTURE.md §1.3): "x" (layout 1,
   *  the default) 1 front-right, 2 rear-right, 3 rear-left, 4 front-left;
   *  "+" (layout 2) 1 front, 2 right, 3 rear, 4 left. */
  function hubs() {
    const l = DATA.vehicle.arm_length;
    if (DATA.vehicle.layout === 2) {
      return [[l, 0, 0], [0, l, 0], [-l, 0, 0], [0, -l, 0]];
    }
    const a = l / Math.SQRT2;
    return [[a, a, 0], [-a, a, 0], [-a, -a, 0], [a, -a, 0]];
  }

  /** Points of a circle of `radius` about `centre` in the body x-y plane. */
  function bodyCircle(centre, radius, segments) {
    const points = [];
    for (let k = 0; k < segments; k++) {
      const a = 2 * Math.PI * k / segments;
      points.push([centre[0] + radius * Math.cos(a), centre[1] + radius * Math.sin(a), centre[2]]);
    }
    return points;
  }

  /** The rotor disk's fill: more opaque the faster it spins (400-1000 rad/s). */
  function diskFill(omega) {
    const k = Math.min(1, Math.max(0, (omega - 400) / 600));
    return "rgba(40, 40, 40, " + (0.12 + 0.5 * k).toFixed(3) + ")";
  }

  /** The vehicle at state `s`, `magnify` times its size, as depth-sorted
   *  parts (arms, body plate, nose triangle, thrust axis, rotor disks).
   *  Returns the screen positions of its centre, nose and hubs [CSS px]. */
  function drawVehicle(ctx, cf, s, magnify, colour) {
    const R = rotation(s.phi, s.theta, s.psi);
    const centre = [s.x, s.y, s.z];
    const world = (b) => add(centre, scale(apply(R, b), magnify));
    const cam = (b) => toCamera(cf, world(b));
    const parts = [];
    const depth = (points) => points.reduce((sum, p) => sum + p[2], 0) / points.length;
    const visible = (points) => points.every((p) => p[2] >= NEAR);
    // a filled or stroked polygon of body points
    const polygon = (body, fill, stroke, width, closed) => {
      const c = body.map(cam);
      if (visible(c)) parts.push({ depth: depth(c), c, fill, stroke, width, closed });
    };
    hubs().forEach((h, i) => {
      const front = i === 0 || i === 3;
      polygon([[0, 0, 0], h], null, front ? "rgb(210, 40, 30)" : "rgb(60, 60, 60)", 4, false);
      polygon(bodyCircle(h, DATA.vehicle.rotor_radius, 28), diskFill(s.omega[i]), colour, 1.5, true);
    });
    polygon([[0.07, 0.07, 0], [-0.07, 0.07, 0], [-0.07, -0.07, 0], [0.07, -0.07, 0]], "rgb(45, 50, 60)",
      "rgb(20, 20, 20)", 1, true);
    polygon([[0.3, 0, -0.02], [0.12, 0.06, -0.02], [0.12, -0.06, -0.02]], "rgb(230, 40, 30)", "rgb(120, 0, 0)", 1, true);
    polygon([[0, 0, 0], [0, 0, -0.35]], null, "rgb(240, 150, 20)", 3, false);
    parts.sort((a, b) => b.depth - a.depth);
    for (const p of parts) {
      ctx.beginPath();
      p.c.forEach((q, k) => (k === 0 ? ctx.moveTo(...toScreen(cf, q)) : ctx.lineTo(...toScreen(cf, q))));
      if (p.closed) ctx.closePath();
      if (p.fill) { ctx.fillStyle = p.fill; ctx.fill(); }
      ctx.strokeStyle = p.stroke;
      ctx.lineWidth = p.width;
      ctx.stroke();
    }
    return screenPoints(ctx, cf, world);
  }

  /** Screen positions [CSS px] of the vehicle's centre, nose and hubs (null
   *  behind the camera); the hubs are labelled with their rotor numbers. */
  function screenPoints(ctx, cf, world) {
    const project = (b) => {
      const c = toCamera(cf, world(b));
      if (c[2] < NEAR) return null;
      const [x, y] = toScreen(cf, c);
      return { x, y };
    };
    const rotors = hubs().map((h) => project(scale(h, 1.45)));
    ctx.fillStyle = "rgb(20, 20, 20)";
    ctx.font = "12px system-ui, sans-serif";
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    rotors.forEach((p, i) => p && ctx.fillText(String(i + 1), p.x, p.y));
    return { centre: project([0, 0, 0]), nose: project([0.3, 0, 0]), rotors };
  }

  /** Text lines at the top left of a view. */
  function drawLabel(ctx, view, s, time, magnify) {
    const lines = [
      view.flight.label + "   t = " + time.toFixed(2) + " s",
      "φ " + (s.phi * DEG).toFixed(1) + "°   θ " + (s.theta * DEG).toFixed(1) + "°   ψ " +
        (s.psi * DEG).toFixed(1) + "°   γ " + (s.inclination * DEG).toFixed(1) + "°",
      "h " + s.altitude.toFixed(2) + " m   north " + s.x.toFixed(1) + " m   east " + s.y.toFixed(1) +
        " m   " + s.speed.toFixed(2) + " m/s",
      "ω " + s.omega.map((w) => w.toFixed(0)).join(" ") + " rad/s" +
        (magnify > 1.05 ? "   (vehicle drawn ×" + magnify.toFixed(0) + ")" : ""),
    ];
    ctx.font = "13px system-ui, sans-serif";
    ctx.textAlign = "left";
    ctx.textBaseline = "top";
    ctx.fillStyle = "rgba(255, 255, 255, 0.75)";
    ctx.fillRect(6, 6, 8 + Math.max(...lines.map((l) => ctx.measureText(l).width)), 8 + 17 * lines.length);
    lines.forEach((l, k) => {
      ctx.fillStyle = k === 0 ? view.colour : "rgb(30, 30, 30)";
      ctx.fillText(l, 10, 10 + 17 * k);
    });
  }

  /** North and east arrows as the camera sees them (bottom right). */
  function drawCompass(ctx, cf, width, height) {
    const [ox, oy, len] = [width - 42, height - 42, 26];
    const arrow = (dir, name) => {
      const dx = dot(dir, cf.right);
      const dy = -dot(dir, cf.up);
      const n = Math.hypot(dx, dy) || 1;
      ctx.beginPath();
      ctx.moveTo(ox, oy);
      ctx.lineTo(ox + len * dx / n, oy + len * dy / n);
      ctx.stroke();
      ctx.fillText(name, ox + (len + 9) * dx / n, oy + (len + 9) * dy / n);
    };
    ctx.strokeStyle = "rgb(40, 40, 40)";
    ctx.fillStyle = "rgb(40, 40, 40)";
    ctx.lineWidth = 1.5;
    ctx.font = "12px system-ui, sans-serif";
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    arrow([1, 0, 0], "N");
    arrow([0, 1, 0], "E");
  }

  /** Both paths from above (north up) in an inset at the bottom left, with
   *  this view's vehicle as a dot. */
  function drawMap(ctx, view, s, height) {
    const [w, h, pad] = [150, 110, 8];
    const [x0, y0] = [8, height - h - 8];
    let [nMin, nMax, eMin, eMax] = [Infinity, -Infinity, Infinity, -Infinity];
    for (const f of FLIGHTS) {
      for (let i = 0; i < f.columns.t.length; i++) {
        nMin = Math.min(nMin, f.columns.x[i]); nMax = Math.max(nMax, f.columns.x[i]);
        eMin = Math.min(eMin, f.columns.y[i]); eMax = Math.max(eMax, f.columns.y[i]);
      }
    }
    const k = Math.min((w - 2 * pad) / Math.max(1, eMax - eMin), (h - 2 * pad) / Math.max(1, nMax - nMin));
    const px = (e) => x0 + pad + (e - eMin) * k;
    const py = (n) => y0 + h - pad - (n - nMin) * k;
    ctx.fillStyle = "rgba(255, 255, 255, 0.8)";
    ctx.fillRect(x0, y0, w, h);
    ctx.strokeStyle = "rgb(160, 160, 160)";
    ctx.lineWidth = 1;
    ctx.strokeRect(x0, y0, w, h);
    FLIGHTS.forEach((f, i) => {
      ctx.beginPath();
      for (let j = 0; j < f.columns.t.length; j += 5) {
        const [X, Y] = [px(f.columns.y[j]), py(f.columns.x[j])];
        if (j === 0) ctx.moveTo(X, Y); else ctx.lineTo(X, Y);
      }
      ctx.strokeStyle = colourOf(f, i);
      ctx.lineWidth = f === view.flight ? 2 : 1;
      ctx.stroke();
    });
    ctx.beginPath();
    ctx.arc(px(s.y), py(s.x), 4, 0, 2 * Math.PI);
    ctx.fillStyle = view.colour;
    ctx.fill();
    ctx.fillStyle = "rgb(60, 60, 60)";
    ctx.font = "11px system-ui, sans-serif";
    ctx.textAlign = "left";
    ctx.textBaseline = "top";
    ctx.fillText("top view, N ↑", x0 + 4, y0 + 3);
  }

  /** One 3-D view: a canvas showing one flight. */
  function View(canvas, flight, colour) {
    this.canvas = canvas;
    this.flight = flight;
    this.colour = colour;
    this.ctx = canvas.getContext("2d");
  }

  /** Size the canvas's backing store to its CSS size. */
  View.prototype.layout = function () {
    resizeCanvas(this.canvas);
  };

  /** Draw the view at `time` [s]; returns its entry of window.replay. */
  View.prototype.draw = function (time) {
    const ctx = this.ctx;
    const { width, height } = cssSize(this.canvas);
    const s = stateAt(this.flight, time);
    const cf = cameraFrame([s.x, s.y, s.z], width, height);
    const magnify = Math.max(1, camera.distance / 6);
    ctx.save();
    ctx.setTransform(devicePixelRatio, 0, 0, devicePixelRatio, 0, 0);
    drawBackground(ctx, cf, width, height);
    drawGrid(ctx, cf, s);
    drawPaths(ctx, cf, this, s, time);
    const screen = drawVehicle(ctx, cf, s, magnify, this.colour);
    drawLabel(ctx, this, s, time, magnify);
    drawCompass(ctx, cf, width, height);
    drawMap(ctx, this, s, height);
    ctx.restore();
    screen.scale = magnify;
    return Object.assign({ name: this.flight.name, label: this.flight.label }, s, { screen });
  };

  // ------------------------------------------------------------------
  // Canvas sizing
  // ------------------------------------------------------------------

  /** The canvas's size in CSS px. */
  function cssSize(canvas) {
    return { width: canvas.width / devicePixelRatio, height: canvas.height / devicePixelRatio };
  }

  /** Give the canvas a backing store of its CSS size times the pixel ratio. */
  function resizeCanvas(canvas) {
    const w = Math.max(50, Math.round(canvas.clientWidth * devicePixelRatio));
    const h = Math.max(50, Math.round(canvas.clientHeight * devicePixelRatio));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
  }

  // ------------------------------------------------------------------
  // Plots: the paper's Figs. 15-20
  // ------------------------------------------------------------------

  const col = (f, key) => f.columns[key];
  const inDegrees = (y) => y.map((v) => v * DEG);

  // each figure: its values and its reference (the autopilot's input) per flight
  const FIGURES = [
    { id: "roll", title: "Fig. 15 Roll angle φ", unit: "deg",
      value: (f) => inDegrees(col(f, "phi")), reference: (f) => inDegrees(col(f, "phi_ref")), refName: "φ_ref" },
    { id: "pitch", title: "Fig. 16 Pitch angle θ", unit: "deg",
      value: (f) => inDegrees(col(f, "theta")), reference: (f) => inDegrees(col(f, "theta_ref")), refName: "θ_ref" },
    { id: "speed", title: "Fig. 17 Horizontal speed", unit: "m/s",
      value: (f) => col(f, "vn").map((vn, i) => Math.hypot(vn, col(f, "ve")[i])) },
    { id: "inclination", title: "Fig. 18 Inclination angle γ", unit: "deg",
      value: (f) => inDegrees(col(f, "gamma")) },
    { id: "altitude", title: "Fig. 19 Altitude h", unit: "m",
      value: (f) => col(f, "h"), reference: (f) => col(f, "h_hold"), refName: "h_hold" },
    { id: "azimuth", title: "Fig. 20 Azimuth angle ψ", unit: "deg",
      value: (f) => inDegrees(col(f, "psi")), reference: (f) => inDegrees(col(f, "psi_ref")), refName: "ψ_ref" },
  ];

  const MARGIN = { left: 56, right: 12, top: 40, bottom: 34 };

  /** About `count` round tick values covering [lo, hi]. */
  function ticks(lo, hi, count) {
    const raw = (hi - lo) / Math.max(1, count);
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 2.5, 5, 10].map((m) => m * p).find((s) => s >= raw) || 10 * p;
    const out = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < 1e-12 ? 0 : v);
    return { values: out, decimals: Math.max(0, -Math.floor(Math.log10(step) + 1e-9)) };
  }

  /** One interactive plot of a figure: static curves cached off screen, the
   *  cursor (slider time) and the hover line drawn over them. */
  function Plot(figure, parent) {
    this.figure = figure;
    const box = document.createElement("figure");
    box.className = "plot";
    box.id = "plot-" + figure.id;
    this.canvas = document.createElement("canvas");
    this.canvas.setAttribute("aria-label", figure.title);
    this.readout = document.createElement("div");
    this.readout.className = "readout";
    box.append(this.canvas, this.readout);
    parent.append(box);
    this.ctx = this.canvas.getContext("2d");
    this.layer = document.createElement("canvas");
    this.hoverTime = null;
    this.series = FLIGHTS.map((f, i) => ({
      flight: f, colour: colourOf(f, i), t: f.columns.t, y: figure.value(f),
      ref: figure.reference ? figure.reference(f) : null,
    }));
    this.yRange();
    this.listen();
  }

  /** The y range of every series and reference, padded 8 %. */
  Plot.prototype.yRange = function () {
    let [lo, hi] = [Infinity, -Infinity];
    for (const s of this.series) {
      for (const arr of [s.y, s.ref]) {
        if (!arr) continue;
        for (const v of arr) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      }
    }
    if (!Number.isFinite(lo)) [lo, hi] = [0, 1];
    const pad = Math.max((hi - lo) * 0.08, 1e-6 * Math.max(1, Math.abs(hi)));
    this.y0 = lo - pad;
    this.y1 = hi + pad;
  };

  /** Pixel x [CSS px] of a time [s], and the inverse. */
  Plot.prototype.px = function (t) {
    return MARGIN.left + (t / T_END) * (this.w - MARGIN.left - MARGIN.right);
  };
  Plot.prototype.timeAt = function (x) {
    const t = (x - MARGIN.left) / (this.w - MARGIN.left - MARGIN.right) * T_END;
    return Math.min(T_END, Math.max(0, t));
  };
  /** Pixel y [CSS px] of a value. */
  Plot.prototype.py = function (v) {
    return this.h - MARGIN.bottom - (v - this.y0) / (this.y1 - this.y0) * (this.h - MARGIN.top - MARGIN.bottom);
  };

  /** Mouse: hover shows values, a click sets the time. */
  Plot.prototype.listen = function () {
    const x = (e) => e.clientX - this.canvas.getBoundingClientRect().left;
    this.canvas.addEventListener("mousemove", (e) => { this.hoverTime = this.timeAt(x(e)); this.draw(current.time); });
    this.canvas.addEventListener("mouseleave", () => { this.hoverTime = null; this.draw(current.time); });
    this.canvas.addEventListener("click", (e) => setTime(this.timeAt(x(e))));
  };

  /** Size the canvas and redraw the static layer (axes, grid, curves). */
  Plot.prototype.layout = function () {
    resizeCanvas(this.canvas);
    ({ width: this.w, height: this.h } = cssSize(this.canvas));
    this.layer.width = this.canvas.width;
    this.layer.height = this.canvas.height;
    const ctx = this.layer.getContext("2d");
    ctx.setTransform(devicePixelRatio, 0, 0, devicePixelRatio, 0, 0);
    this.drawAxes(ctx);
    for (const s of this.series) {
      if (s.ref) this.drawCurve(ctx, s.t, s.ref, s.colour, 1, [4, 3], 0.6);
    }
    for (const s of this.series) this.drawCurve(ctx, s.t, s.y, s.colour, 1.6, [], 1);
    this.drawLegend(ctx);
  };

  /** Frame, grid, tick labels, axis titles. */
  Plot.prototype.drawAxes = function (ctx) {
    const [l, r, t, b] = [MARGIN.left, this.w - MARGIN.right, MARGIN.top, this.h - MARGIN.bottom];
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, this.w, this.h);
    ctx.font = "11px system-ui, sans-serif";
    ctx.strokeStyle = "#e3e7ec";
    ctx.fillStyle = "#444";
    ctx.lineWidth = 1;
    const xt = ticks(0, T_END, 8);
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    for (const v of xt.values) {
      const x = Math.round(this.px(v)) + 0.5;
      ctx.beginPath(); ctx.moveTo(x, t); ctx.lineTo(x, b); ctx.stroke();
      ctx.fillText(v.toFixed(xt.decimals), x, b + 4);
    }
    const yt = ticks(this.y0, this.y1, 5);
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    for (const v of yt.values) {
      const y = Math.round(this.py(v)) + 0.5;
      ctx.beginPath(); ctx.moveTo(l, y); ctx.lineTo(r, y); ctx.stroke();
      ctx.fillText(v.toFixed(yt.decimals), l - 5, y);
    }
    ctx.strokeStyle = "#888";
    ctx.strokeRect(l + 0.5, t + 0.5, r - l, b - t);
    ctx.fillStyle = "#1d232b";
    ctx.font = "600 12.5px system-ui, sans-serif";
    ctx.textAlign = "left";
    ctx.textBaseline = "top";
    ctx.fillText(this.figure.title + " [" + this.figure.unit + "]", l, 6);
    ctx.font = "11px system-ui, sans-serif";
    ctx.textAlign = "right";
    ctx.textBaseline = "bottom";
    ctx.fillText("time t [s]", r, this.h - 2);
  };

  /** One curve (NaN: a gap). */
  Plot.prototype.drawCurve = function (ctx, t, y, colour, width, dash, alpha) {
    ctx.save();
    ctx.beginPath();
    let penDown = false;
    for (let i = 0; i < t.length; i++) {
      if (!Number.isFinite(y[i])) { penDown = false; continue; }
      const [X, Y] = [this.px(t[i]), this.py(y[i])];
      if (penDown) ctx.lineTo(X, Y); else ctx.moveTo(X, Y);
      penDown = true;
    }
    ctx.globalAlpha = alpha;
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.setLineDash(dash);
    ctx.stroke();
    ctx.restore();
  };

  /** Legend at the top right, under the title: one entry per flight, and
   *  the reference. */
  Plot.prototype.drawLegend = function (ctx) {
    const entries = this.series.map((s) => [s.flight.name, s.colour, []]);
    if (this.figure.refName) entries.push([this.figure.refName, "#777", [4, 3]]);
    ctx.font = "11px system-ui, sans-serif";
    ctx.textBaseline = "middle";
    ctx.textAlign = "left";
    let x = this.w - MARGIN.right;
    for (const [name, colour, dash] of entries.reverse()) {
      x -= ctx.measureText(name).width + 30;
      ctx.strokeStyle = colour;
      ctx.lineWidth = 2;
      ctx.setLineDash(dash);
      ctx.beginPath(); ctx.moveTo(x, 29); ctx.lineTo(x + 20, 29); ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = "#333";
      ctx.fillText(name, x + 24, 29);
    }
  };

  /** The values of every series (and the first reference) at `time`, as text. */
  Plot.prototype.valuesAt = function (time) {
    const unit = this.figure.unit === "deg" ? "°" : " " + this.figure.unit;
    const parts = this.series.map((s) => s.flight.name + " " + interp(s.t, s.y, time).toFixed(2) + unit);
    const s0 = this.series[0];
    if (s0.ref) parts.push(this.figure.refName + " " + interp(s0.t, s0.ref, time).toFixed(2) + unit);
    return "t = " + time.toFixed(2) + " s: " + parts.join(" · ");
  };

  /** Blit the static layer, then the cursor at `time` and the hover line. */
  Plot.prototype.draw = function (time) {
    const ctx = this.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.layer, 0, 0);
    ctx.setTransform(devicePixelRatio, 0, 0, devicePixelRatio, 0, 0);
    const [t, b] = [MARGIN.top, this.h - MARGIN.bottom];
    const vertical = (x, style, dash) => {
      ctx.beginPath(); ctx.moveTo(x, t); ctx.lineTo(x, b);
      ctx.strokeStyle = style; ctx.lineWidth = 1; ctx.setLineDash(dash); ctx.stroke(); ctx.setLineDash([]);
    };
    vertical(this.px(time), "#111", []);
    for (const s of this.series) {
      ctx.beginPath();
      ctx.arc(this.px(time), this.py(interp(s.t, s.y, time)), 3.5, 0, 2 * Math.PI);
      ctx.fillStyle = s.colour;
      ctx.fill();
    }
    if (this.hoverTime !== null) vertical(this.px(this.hoverTime), "#666", [3, 3]);
    this.readout.textContent = (this.hoverTime !== null ? "hover " : "") +
      this.valuesAt(this.hoverTime !== null ? this.hoverTime : time);
  };

  // ------------------------------------------------------------------
  // The page: views, plots, controls, playback
  // ------------------------------------------------------------------

  const views = FLIGHTS.map((f, i) => {
    const canvas = document.getElementById("view-" + f.name);
    if (!canvas) throw new Error("replay.html has no canvas view-" + f.name);
    return new View(canvas, f, colourOf(f, i));
  });
  const plots = FIGURES.map((fig) => new Plot(fig, document.getElementById("plots")));
  const slider = document.getElementById("time-slider");
  const playButton = document.getElementById("play-pause");
  const distanceSlider = document.getElementById("camera-distance");
  const current = { time: 0, playing: false, speed: 1, frames: 0 };

  /** Camera distance [m] <-> the logarithmic distance slider's value in [0, 1]. */
  const distanceOf = (v) => DISTANCE_MIN * Math.pow(DISTANCE_MAX / DISTANCE_MIN, v);
  const sliderOf = (d) => Math.log(d / DISTANCE_MIN) / Math.log(DISTANCE_MAX / DISTANCE_MIN);

  /** Redraw everything at the current time and publish window.replay. */
  function render() {
    const vehicles = views.map((v) => v.draw(current.time));
    for (const p of plots) p.draw(current.time);
    slider.value = String(current.time);
    document.getElementById("time-readout").textContent = current.time.toFixed(2) + " s";
    document.getElementById("camera-readout").textContent = camera.distance.toFixed(1) + " m";
    for (const v of vehicles) {
      const caption = document.getElementById("state-" + v.name);
      if (caption) caption.textContent = "h " + v.altitude.toFixed(2) + " m, " + v.speed.toFixed(2) + " m/s";
    }
    current.frames += 1;
    window.replay = {
      time: current.time,
      tEnd: T_END,
      playing: current.playing,
      speed: current.speed,
      frames: current.frames,
      camera: { azimuth: camera.azimuth, elevation: camera.elevation, distance: camera.distance },
      vehicles,
    };
  }

  /** Go to `time` [s] (clamped to the flight) and redraw. */
  function setTime(time) {
    current.time = Math.min(T_END, Math.max(0, time));
    render();
  }

  /** Size every canvas to the layout, then redraw. */
  function layout() {
    for (const v of views) v.layout();
    for (const p of plots) p.layout();
    render();
  }

  let lastStamp = null;

  /** One animation frame of playback: advance by the wall time elapsed. */
  function tick(stamp) {
    if (!current.playing) return;
    if (lastStamp !== null) {
      const time = current.time + current.speed * (stamp - lastStamp) / 1000;
      if (time >= T_END) {
        current.time = T_END;
        setPlaying(false);
        return;
      }
      setTime(time);
    }
    lastStamp = stamp;
    requestAnimationFrame(tick);
  }

  /** Start or stop playback (from the start when at the end). */
  function setPlaying(on) {
    current.playing = on;
    playButton.textContent = on ? "Pause" : "Play";
    if (on) {
      if (current.time >= T_END) current.time = 0;
      lastStamp = null;
      requestAnimationFrame(tick);
    }
    render();
  }

  /** Camera by mouse: drag turns both views, the wheel zooms. */
  function listenCamera(canvas) {
    let drag = null;
    canvas.addEventListener("pointerdown", (e) => {
      drag = { x: e.clientX, y: e.clientY };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener("pointermove", (e) => {
      if (!drag) return;
      camera.azimuth += (e.clientX - drag.x) * 0.01;
      camera.elevation = Math.min(85 / DEG, Math.max(-30 / DEG, camera.elevation + (e.clientY - drag.y) * 0.01));
      drag = { x: e.clientX, y: e.clientY };
      render();
    });
    canvas.addEventListener("pointerup", () => { drag = null; });
    canvas.addEventListener("wheel", (e) => {
      e.preventDefault();
      setDistance(camera.distance * Math.exp(e.deltaY * 0.001));
    }, { passive: false });
  }

  /** Camera distance [m], clamped, mirrored in its slider. */
  function setDistance(d) {
    camera.distance = Math.min(DISTANCE_MAX, Math.max(DISTANCE_MIN, d));
    distanceSlider.value = String(sliderOf(camera.distance));
    render();
  }

  slider.max = String(T_END);
  slider.step = String(DATA.spacing);
  slider.addEventListener("input", () => setTime(parseFloat(slider.value)));
  playButton.addEventListener("click", () => setPlaying(!current.playing));
  document.getElementById("speed").addEventListener("change", (e) => {
    current.speed = parseFloat(e.target.value);
    render();
  });
  distanceSlider.addEventListener("input", () => setDistance(distanceOf(parseFloat(distanceSlider.value))));
  for (const v of views) listenCamera(v.canvas);
  document.addEventListener("keydown", (e) => {
    // a focused button or select handles its own keys (Space would click twice)
    if (e.target instanceof HTMLSelectElement || e.target instanceof HTMLButtonElement) return;
    if (e.key === " ") { e.preventDefault(); setPlaying(!current.playing); }
    if (e.key === "ArrowRight" && e.target !== slider) setTime(current.time + 0.1);
    if (e.key === "ArrowLeft" && e.target !== slider) setTime(current.time - 0.1);
  });
  window.addEventListener("resize", layout);

  distanceSlider.value = String(sliderOf(camera.distance));
  layout();
  document.body.dataset.ready = "1";
})();
