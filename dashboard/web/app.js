// app.js: the vbrl dashboard page. One server-sent-events stream (/api/events) brings a snapshot
// up to 4 times a second (server, status, curve tail, agents, the chosen robot's path and frame
// metadata, table version); the whole curve, the table, a frame and a state's Q values are
// fetched only when they changed or were asked for. Nothing here needs a build step.
'use strict';

const $ = (id) => document.getElementById(id);
const PAGE_SIZE = 20;           // agents listed per page: the DOM stays small with 256 agents
const FIELD_SIDE = 200;         // field units (common/field.h)
const GOAL_POSTS = [75, 125];   // x of the posts on the goal line y = 200
const ROBOT_W = 16, ROBOT_L = 20, BALL_R = 3;

const page = {
  curve: [], epoch: -1,         // [episodes, goals, stage, stage_success]; epoch of the server's curve
  table: null, tableVersion: -1, tableLoading: false,
  agents: [], agentPage: 0, chosen: '',
  frameSeq: 0, frameLoading: false,
  policyState: -1,
  roles: {},                    // every role but the first: name -> {curve, epoch, loading}
};
window.vbrlDashboard = page;  // read by tests/browser

// ---- the stream ------------------------------------------------------------------------------
function connect() {
  const events = new EventSource('api/events');
  events.onopen = () => setLink(true);
  events.onerror = () => setLink(false);
  events.onmessage = (e) => onSnapshot(JSON.parse(e.data));
}

function setLink(up) {
  $('link').textContent = up ? 'live' : 'disconnected';
  $('link').className = 'link ' + (up ? 'up' : 'down');
}

function onSnapshot(s) {
  showServer(s.server, s.status);
  mergeCurve(s.curve);
  showRoles(s.roles || []);
  page.agents = s.agents.rows;
  page.chosen = s.view.agent;
  showAgents(s.agents);
  showView(s.view);
  if (s.table.version !== page.tableVersion) loadTable(s.table.version);
  showRejected(s.status);
}

// ---- server and curriculum -------------------------------------------------------------------
function showServer(server, status) {
  if (!server) return;
  const stale = server.heard_s_ago > 15 ? ` (last heard ${server.heard_s_ago} s ago)` : '';
  $('server').textContent = `${server.server_id}: ${server.learn_episodes} learning episodes, ${server.learn_goals} goals, ` +
    `${server.updates} updates, epsilon ${server.epsilon.toFixed(3)}, ${server.states} states${stale}`;
  const stage = status && status.stage !== undefined ? status : server;
  $('stage').textContent = `curriculum stage ${stage.stage + 1} of ${stage.stage_count}, difficulty ` +
    `${Number(stage.stage_difficulty).toFixed(2)}, recent success ${(100 * stage.stage_success).toFixed(0)}%`;
}

// Appends a snapshot's curve tail c to holder.curve (the main curve: page; a role's: its entry),
// or fetches the whole curve from url when the epoch changed or points were missed; then draw().
function mergeCurve(c, holder = page, url = 'api/curve', draw = () => drawCurve()) {
  const last = holder.curve.length ? holder.curve[holder.curve.length - 1][0] : -1;
  const fresh = c.tail.filter((p) => p[0] > last);
  const gap = fresh.length === c.tail.length && c.count > c.tail.length && holder.curve.length < c.count - c.tail.length;
  if (c.epoch !== holder.epoch || gap) {
    if (holder.loading) return;
    holder.loading = true;
    fetch(url).then((r) => r.json()).then((full) => {
      holder.curve = full.points; holder.epoch = full.epoch; holder.loading = false; draw();
    }).catch(() => { holder.loading = false; });
    return;
  }
  if (fresh.length) {
    holder.curve.push(...fresh);
    draw();
  }
}

// ---- roles (issue 29): one learning curve for each role but the first, whose is the main one --
function showRoles(roles) {
  const others = roles.slice(1);
  const panel = $('roles');
  panel.hidden = others.length === 0;
  for (const name of Object.keys(page.roles)) {
    if (!others.some((r) => r.name === name)) { page.roles[name].box.remove(); delete page.roles[name]; }
  }
  for (const r of others) {
    let role = page.roles[r.name];
    if (!role) {
      const box = document.createElement('div');
      const title = document.createElement('h3');
      const cv = document.createElement('canvas');
      cv.width = 960; cv.height = 160; cv.className = 'role-curve';
      box.append(title, cv);
      panel.append(box);
      role = page.roles[r.name] = {box, title, canvas: cv, curve: [], epoch: -1, loading: false};
    }
    role.title.textContent = `${r.name}: ${r.learn_episodes} learning episodes, ${r.learn_goals} successes, stage ` +
      `${r.stage + 1} of ${r.stage_count}, epsilon ${Number(r.epsilon).toFixed(3)}, ${r.agents} agents, ${r.states} states`;
    mergeCurve(r.curve, role, 'api/curve?role=' + encodeURIComponent(r.name), () => drawCurve(role.canvas, role.curve));
  }
}

// Success between samples, over a window of about 1/40 of the episodes so far (at least 50).
function successSeries(points) {
  const out = [];
  if (!points.length) return out;
  const window = Math.max(50, points[points.length - 1][0] / 40);
  let j = 0;
  for (let i = 1; i < points.length; ++i) {
    while (j < i - 1 && points[i][0] - points[j + 1][0] >= window) ++j;
    const de = points[i][0] - points[j][0];
    if (de > 0) out.push([points[i][0], (points[i][1] - points[j][1]) / de]);
  }
  return out;
}

// The main curve, or (cv, pts) a role's.
function drawCurve(cv = $('curve'), pts = page.curve) {
  const g = cv.getContext('2d');
  const W = cv.width, H = cv.height, L = 44, R = 60, T = 8, B = 24;
  g.clearRect(0, 0, W, H);
  cv.dataset.points = pts.length;
  if (pts.length < 2) { g.fillText('waiting for the server\'s status samples', L + 10, H / 2); return; }
  const maxE = pts[pts.length - 1][0] || 1, maxG = Math.max(1, pts[pts.length - 1][1]);
  const x = (e) => L + (W - L - R) * e / maxE;
  const y = (v) => T + (H - T - B) * (1 - v);
  // Stage bands.
  for (let i = 0; i < pts.length;) {
    let k = i;
    while (k + 1 < pts.length && pts[k + 1][2] === pts[i][2]) ++k;
    const x0 = x(i ? pts[i - 1][0] : 0), x1 = x(pts[k][0]);
    g.fillStyle = pts[i][2] % 2 ? '#f3f3f3' : '#e6ecf5';
    g.fillRect(x0, T, x1 - x0, H - T - B);
    g.fillStyle = '#888';
    if (x1 - x0 > 26) g.fillText('stage ' + (pts[i][2] + 1), x0 + 3, T + 11);
    i = k + 1;
  }
  // Axes.
  g.strokeStyle = '#999'; g.fillStyle = '#444'; g.lineWidth = 1;
  g.strokeRect(L, T, W - L - R, H - T - B);
  for (const v of [0, 0.25, 0.5, 0.75, 1]) g.fillText(v.toFixed(2), 8, y(v) + 4);
  g.fillText(Math.round(maxG) + ' goals', W - R + 4, T + 10);
  g.fillText('0', W - R + 4, H - B);
  g.fillText('learning episodes', L + (W - L - R) / 2 - 40, H - 6);
  g.fillText(String(maxE), W - R - 30, H - 10);
  const line = (series, colour) => {
    g.strokeStyle = colour; g.lineWidth = 1.5; g.beginPath();
    series.forEach(([e, v], i) => (i ? g.lineTo(x(e), y(v)) : g.moveTo(x(e), y(v))));
    g.stroke();
  };
  line(pts.map((p) => [p[0], p[1] / maxG]), '#2ca02c');
  line(pts.map((p) => [p[0], p[3]]), '#ff7f0e');
  line(successSeries(pts), '#1f77b4');
}

// ---- agents ----------------------------------------------------------------------------------
function showAgents(a) {
  $('agent-counts').textContent = `${a.live} live of ${a.total} (${a.sim} sim, ${a.real} real)` +
    (a.rows.length < a.total ? `, first ${a.rows.length} listed` : '');
  const filter = $('agent-filter').value.trim();
  const rows = filter ? page.agents.filter((r) => r[0].includes(filter)) : page.agents;
  const pages = Math.max(1, Math.ceil(rows.length / PAGE_SIZE));
  page.agentPage = Math.min(page.agentPage, pages - 1);
  $('page-label').textContent = `page ${page.agentPage + 1} of ${pages}`;
  const body = $('agents').tBodies[0];
  const shown = rows.slice(page.agentPage * PAGE_SIZE, (page.agentPage + 1) * PAGE_SIZE);
  while (body.rows.length > shown.length) body.deleteRow(-1);
  shown.forEach((r, i) => {
    const tr = body.rows[i] || body.insertRow();
    const [id, kind, mode, episode, state, action, rate, , gone] = r;
    const cells = [id, kind, mode, episode, state, action, rate];
    while (tr.cells.length < cells.length) tr.insertCell();
    cells.forEach((v, k) => { if (tr.cells[k].textContent !== String(v)) tr.cells[k].textContent = v; });
    tr.className = (gone ? 'gone' : '') + (id === page.chosen ? ' chosen' : '');
    tr.dataset.agent = id;
    tr.dataset.body = kind;
  });
}

$('agents').addEventListener('click', (e) => {
  const tr = e.target.closest('tr');
  if (!tr || !tr.dataset.agent || tr.dataset.body !== 'sim') return;
  fetch('api/select?agent=' + encodeURIComponent(tr.dataset.agent), { method: 'POST' });
});
$('page-prev').onclick = () => { page.agentPage = Math.max(0, page.agentPage - 1); };
$('page-next').onclick = () => { page.agentPage += 1; };

// ---- the chosen robot: top-down view and camera --------------------------------------------
function showView(v) {
  $('view-agent').textContent = v.agent ? `${v.agent}, episode ${v.episode}, ${v.primitives} primitives` : 'no simulated robot heard';
  drawField(v.path, v.others || []);
  const f = v.frame;
  if (f && f.seq !== page.frameSeq && !page.frameLoading) {
    page.frameLoading = true;
    const img = $('camera-img');
    img.onload = img.onerror = () => {
      page.frameLoading = false;
      page.frameSeq = f.seq;
      img.dataset.seq = f.seq;
      drawOutlines(f);
      $('camera-state').textContent = f.label || ('state ' + f.state);
    };
    img.src = 'api/frame.jpg?seq=' + f.seq;
  }
}

// The watched robot's path and pose (blue), the ball's path and place (red), and the field's
// other robots where they stand now (yellow, as the cameras see them: a keeper).
function drawField(path, others = []) {
  const cv = $('field'), g = cv.getContext('2d');
  const M = 10, S = (cv.width - 2 * M) / FIELD_SIDE;
  const px = (x) => M + x * S, py = (y) => M + (FIELD_SIDE - y) * S;  // the goal at the top
  g.fillStyle = '#3c8d3c'; g.fillRect(0, 0, cv.width, cv.height);
  g.strokeStyle = '#fff'; g.lineWidth = 1.5; g.strokeRect(px(0), py(FIELD_SIDE), FIELD_SIDE * S, FIELD_SIDE * S);
  g.strokeStyle = '#2060ff'; g.lineWidth = 5;
  g.beginPath(); g.moveTo(px(GOAL_POSTS[0]), py(FIELD_SIDE) - 2); g.lineTo(px(GOAL_POSTS[1]), py(FIELD_SIDE) - 2); g.stroke();
  if (!path.length) return;
  const trail = (k, colour) => {
    g.strokeStyle = colour; g.lineWidth = 1.5; g.beginPath();
    path.forEach((p, i) => (i ? g.lineTo(px(p[k]), py(p[k + 1])) : g.moveTo(px(p[k]), py(p[k + 1]))));
    g.stroke();
  };
  trail(0, 'rgba(150,200,255,0.9)');
  trail(3, 'rgba(255,160,160,0.9)');
  const [rx, ry, heading, bx, by] = path[path.length - 1];
  const robot = (x, y, h, colour) => {
    g.save();
    g.translate(px(x), py(y));
    g.rotate(-h * Math.PI / 180);  // counter-clockwise in the field is clockwise on screen
    g.fillStyle = colour; g.fillRect(-ROBOT_L / 2 * S, -ROBOT_W / 2 * S, ROBOT_L * S, ROBOT_W * S);
    g.fillStyle = '#fff'; g.fillRect(ROBOT_L / 2 * S - 3, -2, 3, 4);  // the camera, looking ahead
    g.restore();
  };
  for (const [ox, oy, oh] of others) robot(ox, oy, oh, '#e0c000');
  robot(rx, ry, heading, '#1f4fd0');
  cv.dataset.others = others.length;
  g.fillStyle = '#e02020'; g.beginPath(); g.arc(px(bx), py(by), Math.max(3, BALL_R * S), 0, 2 * Math.PI); g.fill();
}

// The detector's ball (a circle of its area) and goal (its extent, with the column heights at
// its two ends), drawn over the frame.
function drawOutlines(f) {
  const cv = $('camera-overlay'), g = cv.getContext('2d');
  const sx = cv.width / (f.width || cv.width), sy = cv.height / (f.height || cv.height);
  g.clearRect(0, 0, cv.width, cv.height);
  g.lineWidth = 2;
  if (f.goal.visible) {
    const o = f.goal;
    g.strokeStyle = '#ffd000';
    g.beginPath();
    g.moveTo(o.min_x * sx, (o.cy - o.left_h / 2) * sy); g.lineTo(o.max_x * sx, (o.cy - o.right_h / 2) * sy);
    g.lineTo(o.max_x * sx, (o.cy + o.right_h / 2) * sy); g.lineTo(o.min_x * sx, (o.cy + o.left_h / 2) * sy);
    g.closePath(); g.stroke();
  }
  if (f.ball.visible) {
    const r = Math.sqrt(f.ball.area / Math.PI);
    g.strokeStyle = '#ff3030';
    g.beginPath(); g.arc(f.ball.cx * sx, f.ball.cy * sy, r * sx + 2, 0, 2 * Math.PI); g.stroke();
  }
}

// ---- the Q table -----------------------------------------------------------------------------
const HEAT = { left: 34, top: 6, cell: 3, row: 16, groupRow: 16 };

function loadTable(version) {
  if (page.tableLoading) return;
  page.tableLoading = true;
  fetch('api/table').then((r) => r.json()).then((t) => {
    page.table = t;
    page.tableVersion = version;
    drawTable();
  }).finally(() => { page.tableLoading = false; });
}

function heatColour(v, max) {
  if (v === null) return '#000';
  const t = Math.max(-1, Math.min(1, v / max));
  if (t >= 0) return `rgb(${Math.round(255 - 225 * t)},${Math.round(255 - 165 * t)},${Math.round(255 - 75 * t)})`;
  return `rgb(255,${Math.round(255 + 200 * t)},${Math.round(255 + 200 * t)})`;
}

function drawTable() {
  const t = page.table, cv = $('qtable');
  const n = t.rows.length;
  $('table-info').textContent = `${n} states x ${t.actions.length} actions (${t.layout}), table hash ${t.hash}; ` +
    'colour: Q (white 0, blue high, red negative), dark mark: greedy action';
  cv.width = HEAT.left + n * HEAT.cell + 4;
  cv.height = HEAT.top + t.actions.length * HEAT.row + HEAT.groupRow + 4;
  const g = cv.getContext('2d');
  let max = 1e-9;
  for (const r of t.rows) for (const v of r[3]) if (v !== null) max = Math.max(max, Math.abs(v));
  g.font = '11px system-ui, sans-serif';
  g.fillStyle = '#333';
  t.actions.forEach((a, k) => g.fillText(a, 6, HEAT.top + k * HEAT.row + 12));
  t.rows.forEach((r, i) => {
    const x = HEAT.left + i * HEAT.cell;
    r[3].forEach((v, k) => { g.fillStyle = heatColour(v, max); g.fillRect(x, HEAT.top + k * HEAT.row, HEAT.cell, HEAT.row); });
    g.fillStyle = '#111';
    g.fillRect(x, HEAT.top + r[2] * HEAT.row + HEAT.row / 2 - 2, HEAT.cell, 4);
  });
  // The ball's part of the labels groups the columns.
  const yLabel = HEAT.top + t.actions.length * HEAT.row + 12;
  let start = 0;
  for (let i = 1; i <= n; ++i) {
    const group = (k) => t.rows[k][1].split(' ')[0];
    if (i < n && group(i) === group(start)) continue;
    const x0 = HEAT.left + start * HEAT.cell;
    g.fillStyle = '#555';
    g.fillRect(x0, HEAT.top, 1, t.actions.length * HEAT.row);
    if ((i - start) * HEAT.cell > 40) g.fillText(group(start), x0 + 2, yLabel);
    start = i;
  }
  cv.dataset.states = n;
}

function stateAt(e) {
  if (!page.table) return null;
  const i = Math.floor((e.offsetX - HEAT.left) / HEAT.cell);
  return i >= 0 && i < page.table.rows.length ? page.table.rows[i] : null;
}

$('qtable').addEventListener('mousemove', (e) => {
  const r = stateAt(e);
  $('qtable-hover').textContent = r ? `state ${r[0]}: ${r[1]}, greedy ${page.table.actions[r[2]]}` : 'click a state (a column) for its Q values';
});
$('qtable').addEventListener('click', (e) => {
  const r = stateAt(e);
  if (r) showPolicy(r[0]);
});

// One state's Q values, asked of the server now (REQ_POLICY), not taken from the last table.
function showPolicy(state) {
  page.policyState = state;
  fetch('api/policy?state=' + state).then((r) => r.json()).then((p) => {
    const box = $('policy');
    box.hidden = false;
    if (p.error) { $('policy-label').textContent = p.error; return; }
    $('policy-label').textContent = `state ${p.state}: ${p.label}, greedy action ${p.greedy}`;
    const body = $('policy-values').tBodies[0];
    body.textContent = '';
    const max = Math.max(1e-9, ...p.q.map(Math.abs));
    p.actions.forEach((action, k) => {
      const q = p.q[k];
      const tr = body.insertRow();
      tr.className = 'q-row' + (action === p.greedy ? ' greedy' : '');
      tr.insertCell().textContent = action;
      tr.insertCell().textContent = q.toFixed(5);
      const bar = tr.insertCell();
      bar.className = 'bar';
      bar.appendChild(document.createElement('div')).style.width = (100 * Math.abs(q) / max).toFixed(1) + '%';
    });
  });
}

// ---- rejected messages -----------------------------------------------------------------------
function showRejected(status) {
  if (!status) return;
  const reasons = Object.entries(status.rejected || {}).filter(([, n]) => n > 0);
  $('rejected-total').textContent = `${status.rejected_total || 0} in all, ${status.control_refused || 0} control requests refused`;
  const body = $('rejected').tBodies[0];
  body.textContent = '';
  if (!reasons.length) { body.insertRow().insertCell().textContent = 'none'; return; }
  for (const [why, n] of reasons.sort((a, b) => b[1] - a[1])) {
    const tr = body.insertRow();
    tr.insertCell().textContent = why;
    tr.insertCell().textContent = n;
  }
}

connect();
