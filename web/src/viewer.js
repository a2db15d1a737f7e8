// The page: choose or paste a plan request, submit it, follow the job,
// then see its cell, its task graph and its sequence replayed in time.

import { Api } from './api.js';
import { GraphView } from './graph_view.js';
import { buildTimeline, configurationAt, objectStateAt } from './plan_timeline.js';
import { SceneView } from './scene_view.js';
import experiment1 from '../../examples/experiment1.json';
import experiment2 from '../../examples/experiment2.json';
import clutter25 from '../../examples/clutter25.json';
import inlineCell from '../../examples/inline_cell.json';
import pandaCell from '../../examples/panda_cell.json';
import tray from '../../examples/tray.json';

const EXAMPLES = {
  experiment1, experiment2, clutter25, inline_cell: inlineCell, panda_cell: pandaCell, tray,
};
const FINAL = new Set(['succeeded', 'failed', 'cancelled']);

const $ = (id) => document.getElementById(id);

function askKey(wasWrong) {
  const dialog = $('key-dialog');
  $('key-message').textContent = wasWrong ? 'That API key was refused; try another.'
    : 'This server needs an API key.';
  $('key-input').value = '';
  dialog.showModal();
  return new Promise((resolve) => {
    dialog.addEventListener('close', () => {
      resolve(dialog.returnValue === 'ok' && $('key-input').value ? $('key-input').value : null);
    }, { once: true });
  });
}

class Viewer {
  constructor() {
    this.api = new Api(askKey);
    this.scene = new SceneView($('view3d'));
    this.graph = new GraphView($('graph'));
    this.scene.onHover = (id) => this.hover(id);
    this.graph.onHover = (id) => this.hover(id);
    this.timeline = null;
    this.time = 0;
    this.playing = false;
    this.offsets = new Map();
    this.loaded = null;  // { job, request, result }
    this.hovered = null;
    this.wire();
  }

  wire() {
    for (const name of Object.keys(EXAMPLES)) $('example-select').add(new Option(name, name));
    $('example-select').addEventListener('change', () => this.chooseExample());
    $('cell-select').addEventListener('change', () => {
      const request = this.editedRequest();
      if (request && typeof request.cell !== 'object') {
        request.cell = $('cell-select').value;
        $('request-text').value = JSON.stringify(request, null, 2);
      }
    });
    $('submit').addEventListener('click', () => this.submit());
    $('open-job').addEventListener('click', () => this.open($('job-id').value.trim()));
    $('refresh-jobs').addEventListener('click', () => this.listJobs());
    $('play').addEventListener('click', () => this.play());
    $('pause').addEventListener('click', () => { this.playing = false; });
    $('scrubber').addEventListener('input', () => this.seek(Number($('scrubber').value)));
    const text = $('request-text');
    text.addEventListener('dragover', (event) => { event.preventDefault(); text.classList.add('dragging'); });
    text.addEventListener('dragleave', () => text.classList.remove('dragging'));
    text.addEventListener('drop', async (event) => {
      event.preventDefault();
      text.classList.remove('dragging');
      const file = event.dataTransfer.files[0];
      if (file) text.value = await file.text();
    });
    this.chooseExample();
    this.loadCells();
  }

  async loadCells() {
    try {
      const { cells } = await this.api.cells();
      for (const cell of cells) $('cell-select').add(new Option(cell.name, cell.name));
    } catch (error) {
      this.state(`cells: ${error.message}`);
    }
  }

  chooseExample() {
    $('request-text').value = JSON.stringify(EXAMPLES[$('example-select').value], null, 2);
  }

  editedRequest() {
    try {
      return JSON.parse($('request-text').value);
    } catch {
      return null;
    }
  }

  state(text) { $('job-state').textContent = text; }

  async submit() {
    const text = $('request-text').value;
    try {
      JSON.parse(text);
    } catch (error) {
      this.state(`not JSON: ${error.message}`);
      return;
    }
    try {
      const job = await this.api.submit(text);
      $('job-id').value = job.id;
      await this.follow(job);
    } catch (error) {
      this.state(error.problem ? this.problemText(error.problem) : error.message);
    }
  }

  problemText(problem) {
    const errors = (problem.errors || []).map((e) => `${e.pointer}: ${e.message}`).join('; ');
    return `${problem.title}${problem.detail ? `: ${problem.detail}` : ''}${errors ? ` (${errors})` : ''}`;
  }

  async follow(job) {
    let current = job;
    while (!FINAL.has(current.status)) {
      this.state(`job ${current.id}: ${current.status}`);
      current = await this.api.job(current.id, 5);
    }
    this.state(`job ${current.id}: ${current.status}`);
    if (current.status === 'succeeded') await this.load(current);
    else if (current.error) this.state(`job ${current.id}: ${current.status} — ${this.problemText(current.error)}`);
    this.listJobs();
  }

  async open(id) {
    if (!/^[0-9a-f]{32}$/.test(id)) {
      this.state('a job id is 32 hex digits');
      return;
    }
    try {
      await this.follow(await this.api.job(id));
    } catch (error) {
      this.state(error.message);
    }
  }

  async listJobs() {
    try {
      const { jobs } = await this.api.jobs(20);
      const list = $('jobs-list');
      list.replaceChildren();
      for (const job of jobs) {
        const item = document.createElement('li');
        item.textContent = `${job.id.slice(0, 12)}… ${job.status}`;
        item.title = `${job.id}, submitted ${job.submitted_at}`;
        item.addEventListener('click', () => { $('job-id').value = job.id; this.open(job.id); });
        list.appendChild(item);
      }
    } catch (error) {
      this.state(error.message);
    }
  }

  async load(job) {
    const request = await this.api.jobRequest(job.id);
    const result = job.result;
    const cell = typeof request.cell === 'string' ? await this.api.cell(request.cell) : request.cell;
    const robots = cell.robots.map((robot) => ({
      ...robot,
      joint_names: robot.joint_names,
      hand: robot.hand || [],
    }));
    const removed = new Set();
    for (const step of result.sequence || []) {
      for (const robot of robots) {
        const action = step[robot.name];
        if (action && action.action === 'remove') removed.add(action.object);
      }
    }
    this.scene.show({ ...cell, robots }, request, removed);
    // Joint names of an inline robot come from its URDF: the chain the
    // planner used is the one the result's trajectories name.
    for (const step of result.sequence || []) {
      for (const robot of robots) {
        const action = step[robot.name];
        const entry = this.scene.robots.get(robot.name);
        if (action && action.trajectory && entry) entry.jointNames = action.trajectory.joint_names;
      }
    }
    this.graph.show(result.graph, robots.map((r) => r.name), removed);
    this.timeline = buildTimeline(result, robots.map((robot) => ({
      name: robot.name, joint_names: this.scene.robots.get(robot.name).jointNames, home: robot.home,
    })));
    this.offsets.clear();
    this.placedAt = new Map();  // a delivered object's world pose once let go
    for (const hold of this.timeline.holds) {
      this.scene.setJoints(hold.robot, configurationAt(this.timeline.arms[hold.robot], hold.from));
      const offset = this.scene.heldOffset(hold.robot, hold.object);
      this.offsets.set(hold, offset);
      if (hold.delivered) {
        this.scene.setJoints(hold.robot, configurationAt(this.timeline.arms[hold.robot], hold.until));
        this.placedAt.set(hold, this.scene.tipMatrix(hold.robot).multiply(offset));
      }
    }
    this.loaded = { job, request, result };
    this.showVerdict(result);
    this.drawTimeline();
    $('scrubber').max = String(this.timeline.duration);
    this.playing = false;
    this.seek(0);
  }

  showVerdict(result) {
    const verdict = $('verdict');
    const check = result.stats && result.stats.check;
    const solved = result.solved ? 'solved' : 'not solved';
    if (!check) {
      verdict.textContent = `${solved}; not checked`;
      verdict.className = result.solved ? 'ok' : 'bad';
    } else {
      verdict.textContent = `${solved}; plan checker: ${check.violations === 0 ? 'no violations'
        : `${check.violations} violations`} (${check.collision_checks} collision checks)`;
      verdict.className = result.solved && check.violations === 0 ? 'ok' : 'bad';
    }
    const list = $('unsolved');
    list.replaceChildren();
    for (const target of result.unsolved || []) {
      const item = document.createElement('li');
      item.className = 'unsolved-target';
      const objects = target.objects && target.objects.length ? ` (${target.objects.join(', ')})` : '';
      item.textContent = `${target.object}: ${target.reason}${objects}${target.detail ? ` — ${target.detail}` : ''}`;
      list.appendChild(item);
    }
  }

  drawTimeline() {
    const container = $('timeline');
    container.replaceChildren();
    const tracks = document.createElement('div');
    tracks.id = 'tracks';
    container.appendChild(tracks);
    const duration = this.timeline.duration || 1;
    const percent = (t) => `${(100 * t) / duration}%`;
    for (const arm of Object.values(this.timeline.arms)) {
      const track = document.createElement('div');
      track.className = 'track';
      track.dataset.robot = arm.name;
      const label = document.createElement('span');
      label.className = 'arm';
      label.textContent = arm.name;
      track.appendChild(label);
      for (const segment of arm.segments) {
        const bar = document.createElement('div');
        bar.className = `segment ${segment.kind}`;
        bar.style.left = percent(segment.t0);
        bar.style.width = percent(segment.t1 - segment.t0);
        bar.title = `step ${segment.step}: ${segment.kind} ${segment.object} (${segment.action})`;
        bar.textContent = segment.kind === 'approach' ? segment.object : '';
        track.appendChild(bar);
      }
      tracks.appendChild(track);
    }
    for (const step of this.timeline.steps) {
      const mark = document.createElement('div');
      mark.className = 'step-mark';
      mark.style.left = percent(step.start);
      mark.title = `step ${step.index}`;
      tracks.appendChild(mark);
    }
    this.cursor = document.createElement('div');
    this.cursor.className = 'cursor';
    tracks.appendChild(this.cursor);
  }

  seek(t) {
    if (!this.timeline) return;
    this.time = Math.min(Math.max(t, 0), this.timeline.duration);
    for (const arm of Object.values(this.timeline.arms)) {
      this.scene.setJoints(arm.name, configurationAt(arm, this.time));
    }
    for (const id of this.scene.objects.keys()) {
      const state = objectStateAt(this.timeline, id, this.time);
      const pose = state.place === 'placed' ? this.placedAt.get(state.hold) : state.hold && this.offsets.get(state.hold);
      this.scene.placeObject(id, state.place, state.hold && state.hold.robot, pose);
    }
    $('scrubber').value = String(this.time);
    $('time').textContent = `${this.time.toFixed(2)} s`;
    if (this.cursor) this.cursor.style.left = `${(100 * this.time) / (this.timeline.duration || 1)}%`;
  }

  play() {
    if (!this.timeline) return;
    if (this.time >= this.timeline.duration) this.seek(0);
    this.playing = true;
    let last = performance.now();
    const tick = (now) => {
      if (!this.playing) return;
      const speed = Number($('speed').value);
      this.seek(this.time + ((now - last) / 1000) * speed);
      last = now;
      if (this.time >= this.timeline.duration) this.playing = false;
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  hover(id) {
    if (this.hovered) {
      this.scene.highlight(this.hovered, false);
      this.graph.highlight(this.hovered, false);
    }
    this.hovered = id;
    if (id) {
      this.scene.highlight(id, true);
      this.graph.highlight(id, true);
    }
  }
}

const viewer = new Viewer();
// What the browser tests read back (tests/web/viewer_test.mjs).
window.reachgraph = {
  viewer,
  seek: (t) => viewer.seek(t),
  time: () => viewer.time,
  duration: () => (viewer.timeline ? viewer.timeline.duration : 0),
  jointValues: (robot) => viewer.scene.jointValues(robot),
  loadedJob: () => (viewer.loaded ? viewer.loaded.job.id : null),
  graphNodes: () => document.querySelectorAll('#graph .node').length,
};
