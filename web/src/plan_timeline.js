// @ts-check
// A plan's sequence on one clock: each step starts when the one before it
// has ended (its duration_s), each arm's timed points are put on that clock,
// and between its actions an arm stands where its last one left it. Joint
// values between points are linear in time, as the plan checker replays
// them and a servoing controller runs them.

/** @typedef {import('./api_types').components['schemas']['Result']} Result */

/**
 * @param {Result} result a finished job's result
 * @param {{name: string, joint_names: string[], home: number[]}[]} robots
 */
export function buildTimeline(result, robots) {
  const arms = {};
  for (const robot of robots) {
    arms[robot.name] = { name: robot.name, joints: robot.joint_names, points: [{ t: 0, q: robot.home }], segments: [] };
  }
  const steps = [];
  const holds = [];  // an object in a hand: from the grasp's close to the release's open
  let start = 0;
  for (const step of result.sequence || []) {
    const duration = step.duration_s || 0;
    steps.push({ index: step.step, start, duration });
    for (const robot of robots) {
      const action = step[robot.name];
      if (!action || !action.trajectory) continue;
      const arm = arms[robot.name];
      let heldFrom = null;
      let heldUntil = Infinity;
      for (const segment of action.trajectory.segments) {
        const points = segment.points.map((p) => ({ t: start + p.t, q: p.q }));
        arm.segments.push({
          kind: segment.kind, step: step.step, object: action.object, action: action.action,
          t0: points[0].t, t1: points[points.length - 1].t,
        });
        for (const point of points) {
          const last = arm.points[arm.points.length - 1];
          if (point.t > last.t || (point.t === last.t && point.q.some((v, i) => v !== last.q[i]))) {
            arm.points.push(point);
          }
        }
        if (segment.kind === 'grasp') heldFrom = points[points.length - 1].t;
        if (segment.kind === 'release') heldUntil = points[points.length - 1].t;
      }
      if (heldFrom !== null) {
        holds.push({
          object: action.object, robot: robot.name, from: heldFrom, until: heldUntil,
          removed: action.action === 'remove', delivered: action.action === 'deliver',
        });
      }
    }
    start += duration;
  }
  return { duration: start, steps, arms, holds };
}

// The arm's joint values at time t (seconds from the plan's start).
export function configurationAt(arm, t) {
  const points = arm.points;
  if (t <= points[0].t) return points[0].q.slice();
  const last = points[points.length - 1];
  if (t >= last.t) return last.q.slice();
  let lo = 0;
  let hi = points.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (points[mid].t <= t) lo = mid; else hi = mid;
  }
  const a = points[lo];
  const b = points[hi];
  const span = b.t - a.t;
  if (span <= 0) return b.q.slice();
  const s = (t - a.t) / span;
  return a.q.map((v, i) => v + (b.q[i] - v) * s);
}

// Where the object is at time t: on the table, in a hand, gone, or put
// down at its place (where the hand let it go).
export function objectStateAt(timeline, object, t) {
  for (const hold of timeline.holds) {
    if (hold.object !== object || t < hold.from) continue;
    if (t < hold.until) return { place: 'held', hold };
    if (hold.removed) return { place: 'gone', hold };
    if (hold.delivered) return { place: 'placed', hold };
  }
  return { place: 'table' };
}
