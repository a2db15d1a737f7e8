// The web page in a real browser: Playwright (playwright-core) driving
// Debian's Chromium against a reachgraph-server started here on a free port.
//   node tests/web/viewer_test.mjs [build_dir]
// Screenshots go to BUILD_DIR/web-artifacts/. Exits non-zero on a failure.
import { spawn } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import assert from 'node:assert/strict';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '../..');
const { chromium } = await import(join(root, 'web/node_modules/playwright-core/index.mjs'));
const buildDir = resolve(process.argv[2] || process.env.REACHGRAPH_BUILD_DIR || join(root, 'build'));
const artifacts = join(buildDir, 'web-artifacts');
mkdirSync(artifacts, { recursive: true });
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

function freePort() {
  return new Promise((done, fail) => {
    const probe = createServer();
    probe.once('error', fail);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => done(port));
    });
  });
}

async function startServer(extraArgs = []) {
  const port = await freePort();
  const child = spawn(join(buildDir, 'server/reachgraph-server'),
    ['--port', String(port), '--bind', '127.0.0.1', '--db', ':memory:', '--roadmap-dir', 'off',
      '--workers', '2', ...extraArgs],
    { stdio: ['ignore', 'ignore', 'pipe'] });
  let log = '';
  child.stderr.on('data', (chunk) => { log += chunk; });
  const base = `http://127.0.0.1:${port}`;
  for (let i = 0; i < 100; ++i) {
    try {
      if ((await fetch(`${base}/healthz`)).ok) return { base, child, log: () => log };
    } catch { /* not up yet */ }
    await new Promise((r) => setTimeout(r, 100));
  }
  child.kill('SIGKILL');
  throw new Error(`reachgraph-server did not start: ${log}`);
}

// The arm's joints at global time t, computed here from the result alone,
// as the page must: steps back to back, points linear in time, an arm
// standing where its last action left it.
function expectedJoints(result, robot, home, t) {
  let start = 0;
  let q = home;
  for (const step of result.sequence) {
    const action = step[robot];
    if (action && action.trajectory) {
      for (const segment of action.trajectory.segments) {
        const points = segment.points;
        for (let i = 0; i < points.length; ++i) {
          const at = start + points[i].t;
          if (at <= t) { q = points[i].q; continue; }
          if (i === 0) return q;
          const before = start + points[i - 1].t;
          const s = (t - before) / (at - before);
          return points[i - 1].q.map((v, j) => v + (points[i].q[j] - v) * s);
        }
      }
    }
    start += step.duration_s;
    if (start > t) return q;
  }
  return q;
}

const failures = [];
async function check(name, body) {
  const started = Date.now();
  try {
    await body();
    console.log(`ok   ${name} (${Date.now() - started} ms)`);
  } catch (error) {
    failures.push(name);
    console.log(`FAIL ${name}\n     ${error.stack || error}`);
  }
}

const browser = await chromium.launch({
  executablePath: chromiumPath,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const server = await startServer();
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  const consoleErrors = [];
  page.on('console', (message) => { if (message.type() === 'error') consoleErrors.push(message.text()); });
  page.on('pageerror', (error) => consoleErrors.push(error.message));

  await check('the page loads with its controls and no console error', async () => {
    await page.goto(`${server.base}/`);
    await page.waitForFunction(() => document.querySelectorAll('#cell-select option').length > 0);
    assert.ok(await page.locator('#view3d canvas').count() === 1, 'a 3D canvas');
    assert.deepEqual(consoleErrors, []);
  });

  let job = null;
  await check('experiment1 submitted through the page ends with its graph, node for node', async () => {
    await page.selectOption('#example-select', 'experiment1');
    await page.click('#submit');
    await page.waitForFunction(() => window.reachgraph.loadedJob() !== null, null, { timeout: 120000 });
    const id = await page.evaluate(() => window.reachgraph.loadedJob());
    job = await (await fetch(`${server.base}/v1/plans/${id}`)).json();
    assert.equal(job.status, 'succeeded');
    assert.ok(job.result.graph.nodes.length > 0);
    assert.equal(await page.locator('#graph .node').count(), job.result.graph.nodes.length);
    for (const node of job.result.graph.nodes) {
      assert.equal(await page.locator(`#graph .node[data-object="${node.object}"]`).count(), 1, node.object);
    }
    assert.match(await page.textContent('#job-state'), /succeeded/);
    assert.match(await page.textContent('#verdict'), /plan checker: no violations/);
  });

  await check('the timeline at a given time puts each arm where its trajectory says', async () => {
    assert.ok(job, 'a finished job');
    const cell = await (await fetch(`${server.base}/v1/cells/dual_ur5`)).json();
    const duration = await page.evaluate(() => window.reachgraph.duration());
    const total = job.result.sequence.reduce((sum, step) => sum + step.duration_s, 0);
    assert.ok(Math.abs(duration - total) < 1e-9, `duration ${duration} vs ${total}`);
    for (const t of [0, 1.234, 4.5, 7.77, duration * 0.9, duration]) {
      await page.evaluate((time) => window.reachgraph.seek(time), t);
      for (const robot of cell.robots) {
        const shown = await page.evaluate((name) => window.reachgraph.jointValues(name), robot.name);
        const expected = expectedJoints(job.result, robot.name, robot.home, t);
        shown.forEach((v, j) => assert.ok(Math.abs(v - expected[j]) < 1e-9,
          `${robot.name} joint ${j} at ${t} s: ${v}, trajectory says ${expected[j]}`));
      }
    }
    // Play runs the clock forward.
    await page.evaluate(() => window.reachgraph.seek(0));
    await page.selectOption('#speed', '5');
    await page.click('#play');
    await page.waitForFunction(() => window.reachgraph.time() > 1, null, { timeout: 10000 });
    await page.click('#pause');
  });

  await check('a screenshot of the 3D view is not blank', async () => {
    await page.evaluate(() => window.reachgraph.seek(6));
    await page.waitForTimeout(200);
    await page.locator('#view3d').screenshot({ path: join(artifacts, 'view3d.png') });
    await page.screenshot({ path: join(artifacts, 'page.png') });
    const colours = await page.evaluate(() => {
      const source = document.querySelector('#view3d canvas');
      const copy = document.createElement('canvas');
      copy.width = 200;
      copy.height = 150;
      const context = copy.getContext('2d');
      context.drawImage(source, 0, 0, copy.width, copy.height);
      const pixels = context.getImageData(0, 0, copy.width, copy.height).data;
      const seen = new Set();
      for (let i = 0; i < pixels.length; i += 4) seen.add((pixels[i] >> 3) << 10 | (pixels[i + 1] >> 3) << 5 | (pixels[i + 2] >> 3));
      return seen.size;
    });
    assert.ok(colours > 50, `only ${colours} colours in the 3D view`);
  });

  await check('an unsolved plan shows its reason', async () => {
    const request = JSON.parse(readFileSync(join(root, 'examples/experiment1.json'), 'utf8'));
    const far = request.objects.find((object) => object.id === 'O2');
    far.pose.position.x = 1.6;  // beyond both arms' reach
    await page.fill('#request-text', JSON.stringify(request));
    const before = await page.evaluate(() => window.reachgraph.loadedJob());
    await page.click('#submit');
    await page.waitForFunction((old) => window.reachgraph.loadedJob() !== old, before, { timeout: 120000 });
    const id = await page.evaluate(() => window.reachgraph.loadedJob());
    const unsolvedJob = await (await fetch(`${server.base}/v1/plans/${id}`)).json();
    const reasons = unsolvedJob.result.unsolved;
    assert.ok(reasons.length > 0, 'the request is unsolved');
    const shown = await page.locator('#unsolved li').allTextContents();
    assert.equal(shown.length, reasons.length);
    for (const target of reasons) {
      assert.ok(shown.some((text) => text.startsWith(`${target.object}: ${target.reason}`)),
        `${target.object}: ${target.reason} in ${JSON.stringify(shown)}`);
    }
    assert.match(await page.textContent('#verdict'), /not solved/);
    await page.screenshot({ path: join(artifacts, 'unsolved.png') });
  });

  await check('a job opened by its id from the list is drawn again', async () => {
    assert.ok(job, 'a finished job');
    await page.click('#refresh-jobs');
    await page.waitForFunction(() => document.querySelectorAll('#jobs-list li').length >= 2);
    await page.fill('#job-id', job.id);
    await page.click('#open-job');
    await page.waitForFunction((id) => window.reachgraph.loadedJob() === id, job.id);
    assert.equal(await page.locator('#graph .node').count(), job.result.graph.nodes.length);
  });

  await check('the API reference at /docs draws the served document', async () => {
    const docs = await browser.newPage();
    const errors = [];
    docs.on('pageerror', (error) => errors.push(error.message));
    await docs.goto(`${server.base}/docs`);
    const openapi = await (await fetch(`${server.base}/v1/openapi.json`)).json();
    const summary = openapi.paths['/v1/plans'].post.summary;
    await docs.getByText(summary).first().waitFor({ timeout: 30000 });
    assert.deepEqual(errors, []);
    await docs.screenshot({ path: join(artifacts, 'docs.png') });
    await docs.close();
  });

  await check('no console error in all of it', async () => {
    assert.deepEqual(consoleErrors, []);
  });
} finally {
  server.child.kill('SIGTERM');
}

const keyed = await startServer(['--api-key', 'sesame']);
try {
  await check('with an API key the page asks for it once and sends it as a Bearer token', async () => {
    const page = await browser.newPage();
    await page.goto(`${keyed.base}/`);
    await page.waitForSelector('#key-dialog[open]');
    await page.fill('#key-input', 'sesame');
    await page.click('#key-dialog button[value="ok"]');
    await page.waitForFunction(() => document.querySelectorAll('#cell-select option').length > 0);
    await page.click('#refresh-jobs');  // a second request: no second question
    await page.waitForTimeout(300);
    assert.equal(await page.locator('#key-dialog[open]').count(), 0);
    await page.close();
  });
} finally {
  keyed.child.kill('SIGTERM');
}

await browser.close();
if (failures.length) {
  console.log(`${failures.length} failed: ${failures.join('; ')}`);
  process.exit(1);
}
console.log('all passed');
