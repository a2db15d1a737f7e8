// The cell in 3D: the robots from their URDF (urdf-loader, collision
// geometry, since that is what the planner sees), their hands, the table,
// and the request's objects coloured by role. World frame z up, metres.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import URDFLoader from 'urdf-loader';

export const ROLE_COLOURS = {
  fixed: 0x8a8f98,
  removable: 0x4f86c6,
  target: 0xf0a030,
  robot: 0xd8dde3,
  hand: 0x5a6270,
};
const REMOVED_EDGE = 0xd0342c;
const HIGHLIGHT = 0x66ff66;

function decodeBase64(text) {
  const bytes = atob(text);
  const out = new Uint8Array(bytes.length);
  for (let i = 0; i < bytes.length; ++i) out[i] = bytes.charCodeAt(i);
  return out.buffer;
}

// A three.js geometry for a request shape, in the shape's own frame (a
// cylinder's axis along z, as the API has it).
export function shapeGeometry(shape) {
  switch (shape.type) {
    case 'box': return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    case 'cylinder': return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.height, 32)
      .rotateX(Math.PI / 2);
    case 'sphere': return new THREE.SphereGeometry(shape.radius, 24, 16);
    case 'mesh': {
      const scale = shape.scale || 1;
      let geometry = null;
      if (shape.format === 'stl') geometry = new STLLoader().parse(decodeBase64(shape.data_base64));
      if (shape.format === 'obj') {
        const group = new OBJLoader().parse(new TextDecoder().decode(decodeBase64(shape.data_base64)));
        group.traverse((child) => { if (!geometry && child.isMesh) geometry = child.geometry; });
      }
      if (!geometry) return new THREE.SphereGeometry(0.02, 8, 6);  // a format drawn as a marker
      return geometry.scale(scale, scale, scale);
    }
    default: return new THREE.SphereGeometry(0.02, 8, 6);
  }
}

export function applyPose(object, pose) {
  const p = (pose && pose.position) || {};
  const o = (pose && pose.orientation) || {};
  object.position.set(p.x || 0, p.y || 0, p.z || 0);
  object.quaternion.set(o.x || 0, o.y || 0, o.z || 0, o.w === undefined ? 1 : o.w);
}

export class SceneView {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f6f8);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(-1.1, -1.6, 1.3);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0.45, 0, 0.15);
    this.controls.update();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(1, -2, 3);
    this.scene.add(sun);
    this.scene.add(new THREE.GridHelper(3, 30, 0xb0b4ba, 0xd8dbe0).rotateX(Math.PI / 2));
    this.root = new THREE.Group();
    this.scene.add(this.root);
    this.objects = new Map();  // id -> { mesh, pose, role }
    this.robots = new Map();   // name -> { urdf, tip, jointNames }
    this.onHover = null;
    this.raycaster = new THREE.Raycaster();
    this.renderer.domElement.addEventListener('pointermove', (event) => this.pointerMoved(event));
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    const loop = () => {
      this.renderer.render(this.scene, this.camera);
      requestAnimationFrame(loop);
    };
    loop();
  }

  resize() {
    const width = Math.max(this.container.clientWidth, 1);
    const height = Math.max(this.container.clientHeight, 1);
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
  }

  clear() {
    this.scene.remove(this.root);
    this.root = new THREE.Group();
    this.scene.add(this.root);
    this.objects.clear();
    this.robots.clear();
  }

  // cell: the cell document (GET /v1/cells/{name}, or an inline cell);
  // request: the plan request; removed: ids the plan takes away.
  show(cell, request, removed) {
    this.clear();
    const targets = new Set((request.targets || []).map((t) => t.object));
    for (const object of cell.fixed || []) this.addObject(object, 'fixed', false);
    for (const object of request.objects || []) {
      const role = object.movable === false ? 'fixed' : targets.has(object.id) ? 'target' : 'removable';
      this.addObject(object, role, removed.has(object.id));
    }
    for (const robot of cell.robots || []) this.addRobot(robot);
  }

  addObject(object, role, removed) {
    const material = new THREE.MeshStandardMaterial({
      color: ROLE_COLOURS[role], roughness: 0.6, metalness: 0.05,
      transparent: role === 'fixed', opacity: role === 'fixed' ? 0.55 : 1,
    });
    const mesh = new THREE.Mesh(shapeGeometry(object.shape), material);
    applyPose(mesh, object.pose);
    mesh.userData = { id: object.id, role };
    if (removed) {
      const edges = new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry, 30),
        new THREE.LineBasicMaterial({ color: REMOVED_EDGE }));
      mesh.add(edges);
    }
    this.root.add(mesh);
    this.objects.set(object.id, {
      mesh, role, removed, position: mesh.position.clone(), quaternion: mesh.quaternion.clone(),
    });
  }

  addRobot(robot) {
    const loader = new URDFLoader();
    loader.parseVisual = false;
    loader.parseCollision = true;
    const meshes = robot.meshes || {};
    loader.loadMeshCb = (path, manager, done) => {
      const name = Object.keys(meshes).find((key) => path.endsWith(key));
      if (!name) return done(null, new Error(`no mesh ${path} in the cell`));
      const shape = { type: 'mesh', ...meshes[name] };
      done(new THREE.Mesh(shapeGeometry(shape)));
    };
    const urdf = loader.parse(robot.urdf);
    const material = new THREE.MeshStandardMaterial({ color: ROLE_COLOURS.robot, roughness: 0.5, metalness: 0.2 });
    urdf.traverse((child) => {
      if (child.isURDFCollider) child.visible = true;
      if (child.isMesh) child.material = material;
    });
    const base = new THREE.Group();
    applyPose(base, robot.base_pose);
    base.add(urdf);
    this.root.add(base);
    const tip = urdf.links[robot.tip_link] || urdf;
    const handMaterial = new THREE.MeshStandardMaterial({ color: ROLE_COLOURS.hand, roughness: 0.5 });
    for (const body of robot.hand || []) {
      const mesh = new THREE.Mesh(shapeGeometry(body.shape), handMaterial);
      applyPose(mesh, body.pose);
      tip.add(mesh);
    }
    this.robots.set(robot.name, { urdf, tip, jointNames: robot.joint_names || Object.keys(urdf.joints) });
    this.setJoints(robot.name, robot.home);
  }

  setJoints(name, q) {
    const robot = this.robots.get(name);
    if (!robot || !q) return;
    robot.jointNames.forEach((joint, i) => robot.urdf.setJointValue(joint, q[i]));
    robot.urdf.updateMatrixWorld(true);
  }

  jointValues(name) {
    const robot = this.robots.get(name);
    if (!robot) return null;
    return robot.jointNames.map((joint) => robot.urdf.joints[joint].angle);
  }

  tipMatrix(name) {
    const robot = this.robots.get(name);
    robot.tip.updateWorldMatrix(true, false);
    return robot.tip.matrixWorld.clone();
  }

  // The object's pose relative to the tip of `robot`, as it is now.
  heldOffset(name, id) {
    const entry = this.objects.get(id);
    const world = new THREE.Matrix4().compose(entry.position, entry.quaternion, new THREE.Vector3(1, 1, 1));
    return this.tipMatrix(name).invert().multiply(world);
  }

  // offset: the object in the tip frame when held; its world pose when placed.
  placeObject(id, place, robot, offset) {
    const entry = this.objects.get(id);
    if (!entry) return;
    entry.mesh.visible = place !== 'gone';
    if (place === 'held') {
      const world = this.tipMatrix(robot).multiply(offset);
      world.decompose(entry.mesh.position, entry.mesh.quaternion, new THREE.Vector3());
    } else if (place === 'placed') {
      offset.decompose(entry.mesh.position, entry.mesh.quaternion, new THREE.Vector3());
    } else {
      entry.mesh.position.copy(entry.position);
      entry.mesh.quaternion.copy(entry.quaternion);
    }
  }

  highlight(id, on) {
    const entry = this.objects.get(id);
    if (!entry) return;
    entry.mesh.material.emissive.setHex(on ? HIGHLIGHT : 0x000000);
    entry.mesh.material.emissiveIntensity = on ? 0.6 : 0;
  }

  pointerMoved(event) {
    if (!this.onHover) return;
    const rect = this.renderer.domElement.getBoundingClientRect();
    const pointer = new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1);
    this.raycaster.setFromCamera(pointer, this.camera);
    const meshes = [...this.objects.values()].map((entry) => entry.mesh);
    const hit = this.raycaster.intersectObjects(meshes, false)[0];
    this.onHover(hit ? hit.object.userData.id : null);
  }
}
