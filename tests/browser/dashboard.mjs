// dashboard.mjs URL SCREENSHOT: the dashboard's page in a real browser (Debian's chromium,
// driven by playwright-core), against the real qserver, sim_agent and vbrl_dashboard that
// dashboard_test.sh started. Checks that the page loads and its stream is live, the agent list
// fills, the learning curve grows, a click on a state of the heat map shows that state's Q
// values (asked of the server), and the camera image changes between two looks; then saves a
// screenshot of the whole page. Exits non-zero, naming the check, when one fails.
import { chromium } from 'playwright-core';

const [url, screenshot] = process.argv.slice(2);
const AGENTS = Number(process.env.VBRL_TEST_AGENTS || 4);

function check(ok, what) {
  if (!ok) throw new Error('check failed: ' + what);
  console.log('ok: ' + what);
}

async function poll(what, fn, timeoutMs) {
  const deadline = Date.now() + timeoutMs;
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() > deadline) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 200));
  }
}

const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  headless: true,
  args: process.getuid && process.getuid() === 0 ? ['--no-sandbox'] : [],
});
try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 1000 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForSelector('#link.up', { timeout: 10000 });
  check(true, 'the page loads and its event stream is live');

  const rows = await poll('the agent list', async () => {
    const n = await page.locator('#agents tbody tr[data-body="sim"]').count();
    return n >= AGENTS ? n : 0;
  }, 15000);
  check(rows >= AGENTS, `the agent list fills (${rows} simulated agents listed)`);

  // The curve's points and its last point's episodes, read from the same array in one go:
  // read apart (or the count from the canvas, drawn a moment later), an event between the
  // reads paired one update's count with the next update's episodes. The canvas must have
  // drawn the points too.
  const curveNow = () => page.evaluate(() => {
    const c = window.vbrlDashboard.curve;
    const drawn = Number(document.getElementById('curve').dataset.points || 0);
    return { points: c.length, drawn, episodes: c.length ? c[c.length - 1][0] : 0 };
  });
  const before = await poll('two curve points', async () => { const n = await curveNow(); return n.points >= 2 ? n : 0; }, 15000);
  const after = await poll('the curve to grow', async () => { const n = await curveNow(); return n.points > before.points ? n : 0; }, 15000);
  check(after.points > before.points && after.episodes > before.episodes && after.drawn >= 2,
    `the curve grows (${before.points} points to ${before.episodes} episodes, then ${after.points} points to ${after.episodes})`);

  const states = await poll('the heat map', () => page.$eval('#qtable', (c) => Number(c.dataset.states || 0)), 15000);
  const target = Math.min(40, states - 1);  // the column of the 41st state of the table
  const expected = await page.evaluate((i) => window.vbrlDashboard.table.rows[i], target);
  await page.click('#qtable', { position: { x: 34 + target * 3 + 1, y: 6 + 4 * 16 + 5 } });
  await page.waitForSelector('#policy:not([hidden]) .q-row', { timeout: 5000 });
  const label = await page.textContent('#policy-label');
  const values = await page.$$eval('#policy .q-row td:nth-child(2)', (tds) => tds.map((td) => Number(td.textContent)));
  const greedyRows = await page.locator('#policy .q-row.greedy').count();
  check(label.includes(`state ${expected[0]}: ${expected[1]}`) && values.length === 9 && values.every(Number.isFinite) && greedyRows === 1,
    `a click on a state shows its Q values (${label}; ${values.join(' ')})`);

  const frameSeq = () => page.$eval('#camera-img', (img) => Number(img.dataset.seq || 0));
  await poll('a camera frame', frameSeq, 15000);
  const first = await page.locator('#camera-img').screenshot();
  const seqFirst = await frameSeq();
  const changed = await poll('another camera image', async () => {
    if ((await frameSeq()) === seqFirst) return false;
    return !(await page.locator('#camera-img').screenshot()).equals(first);
  }, 15000);
  check(changed, `the camera image changes between two looks (frame ${seqFirst} to ${await frameSeq()})`);

  const pathPoints = await page.evaluate(() => document.getElementById('field') && window.vbrlDashboard.chosen);
  check(Boolean(pathPoints), `a simulated robot is shown (${pathPoints})`);
  check(errors.length === 0, 'no script errors on the page' + (errors.length ? ': ' + errors.join('; ') : ''));
  await page.waitForTimeout(600);  // one more snapshot drawn
  await page.screenshot({ path: screenshot, fullPage: true });
  console.log('screenshot: ' + screenshot);
} finally {
  await browser.close();
}
