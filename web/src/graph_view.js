// The manipulation task graph, drawn in layers: targets on top, each
// obstacle one layer below the deepest node whose way it blocks. An arc is
// coloured by the arm whose way it is; AND arcs (obstacles that must all go
// for one way) are solid, OR arcs (another arm's way) dashed.

const SVG = 'http://www.w3.org/2000/svg';
const ARM_COLOURS = ['#2b6cb0', '#c05621', '#2f855a', '#6b46c1'];
const NODE_RADIUS = 17;
const MAX_ROW = 6;

function element(name, attributes, parent) {
  const node = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (parent) parent.appendChild(node);
  return node;
}

function layers(graph) {
  const depth = new Map();
  for (const node of graph.nodes) if (node.target) depth.set(node.object, 0);
  // Longest path from a target, bounded by the node count (the graph may loop).
  for (let pass = 0; pass < graph.nodes.length; ++pass) {
    let changed = false;
    for (const arc of graph.arcs) {
      if (!depth.has(arc.parent)) continue;
      const below = depth.get(arc.parent) + 1;
      if (below < graph.nodes.length && (!depth.has(arc.child) || depth.get(arc.child) < below)) {
        depth.set(arc.child, below);
        changed = true;
      }
    }
    if (!changed) break;
  }
  // Nodes no target's ways reach (asked, then left aside) go below the rest.
  const deepest = Math.max(0, ...depth.values());
  for (const node of graph.nodes) if (!depth.has(node.object)) depth.set(node.object, deepest + 1);
  return depth;
}

export class GraphView {
  constructor(container) {
    this.container = container;
    this.onHover = null;
    this.nodes = new Map();
  }

  show(graph, robots, removed) {
    this.container.replaceChildren();
    this.nodes.clear();
    if (!graph || !graph.nodes.length) return;
    const depth = layers(graph);
    const layered = [];
    for (const node of graph.nodes) {
      const d = depth.get(node.object);
      (layered[d] = layered[d] || []).push(node);
    }
    // A wide layer wraps, so that a cluttered table's graph stays legible.
    const rows = [];
    for (const layer of layered) {
      if (!layer) continue;
      for (let i = 0; i < layer.length; i += MAX_ROW) rows.push(layer.slice(i, i + MAX_ROW));
    }
    const width = Math.max(...rows.map((row) => (row ? row.length : 0))) * 64 + 40;
    const height = rows.length * 72 + 30;
    const svg = element('svg', { viewBox: `0 0 ${width} ${height}`, width: '100%', role: 'img',
      'aria-label': 'task graph' }, this.container);
    const where = new Map();
    rows.forEach((row, r) => {
      (row || []).forEach((node, i) => {
        where.set(node.object, { x: (width / (row.length + 1)) * (i + 1), y: 30 + r * 72 });
      });
    });
    const arcs = element('g', { class: 'arcs' }, svg);
    const armIndex = new Map(robots.map((name, i) => [name, i]));
    for (const arc of graph.arcs) {
      const a = where.get(arc.parent);
      const b = where.get(arc.child);
      if (!a || !b) continue;
      const colour = ARM_COLOURS[(armIndex.get(arc.robot) || 0) % ARM_COLOURS.length];
      const line = element('line', {
        x1: a.x, y1: a.y + NODE_RADIUS, x2: b.x, y2: b.y - NODE_RADIUS, stroke: colour,
        'stroke-width': 2, 'stroke-dasharray': arc.kind === 'or' ? '5 4' : 'none', class: 'arc',
      }, arcs);
      element('title', {}, line).textContent = `${arc.parent} → ${arc.child}: ${arc.robot} (${arc.kind})`;
    }
    const nodes = element('g', { class: 'nodes' }, svg);
    for (const node of graph.nodes) {
      const at = where.get(node.object);
      const group = element('g', { class: 'node', 'data-object': node.object,
        transform: `translate(${at.x},${at.y})` }, nodes);
      const states = Object.entries(node.state || {}).map(([arm, state]) => `${arm}: ${state}`).join(', ');
      element('title', {}, group).textContent = `${node.object}${node.target ? ' (target)' : ''} — ${states}`;
      element('circle', { r: NODE_RADIUS, class: node.target ? 'target' : removed.has(node.object) ? 'removed' : 'obstacle' }, group);
      const label = element('text', { 'text-anchor': 'middle', dy: '0.35em' }, group);
      label.textContent = node.object;
      group.addEventListener('pointerenter', () => this.onHover && this.onHover(node.object));
      group.addEventListener('pointerleave', () => this.onHover && this.onHover(null));
      this.nodes.set(node.object, group);
    }
  }

  highlight(object, on) {
    const group = this.nodes.get(object);
    if (group) group.classList.toggle('highlighted', on);
  }
}
