# Writes examples/panda_cell.json (python3 examples/panda_cell.py > examples/panda_cell.json):
# the inline cell example again with two 7-joint arms, laid out as the
# Franka Panda is published (joint origins, limits and velocities of its
# URDF, its hand frame and prismatic fingers) but with primitive collision
# shapes of our own instead of its STL meshes.
import json, math
H = math.pi / 2
def cyl(r, l, xyz, rpy=(0, 0, 0)):
    return ('<collision><origin xyz="%g %g %g" rpy="%g %g %g"/><geometry><cylinder radius="%g" length="%g"/>'
            '</geometry></collision>' % (*xyz, *rpy, r, l))
def sph(r, xyz):
    return '<collision><origin xyz="%g %g %g"/><geometry><sphere radius="%g"/></geometry></collision>' % (*xyz, r)
def box(size, xyz):
    return '<collision><origin xyz="%g %g %g"/><geometry><box size="%g %g %g"/></geometry></collision>' % (*xyz, *size)
links = {
  'panda_link0': cyl(0.07, 0.2, (0, 0, 0.1)),
  'panda_link1': cyl(0.06, 0.1, (0, 0, -0.08)),
  'panda_link2': cyl(0.055, 0.22, (0, -0.13, 0), (H, 0, 0)),
  'panda_link3': cyl(0.055, 0.05, (0, 0, -0.035)) + sph(0.06, (0.0825, 0, 0)),
  'panda_link4': cyl(0.05, 0.24, (-0.0825, 0.18, 0), (H, 0, 0)),
  'panda_link5': cyl(0.05, 0.07, (0, 0, -0.05)),
  'panda_link6': cyl(0.05, 0.06, (0.05, 0, 0), (0, H, 0)),
  'panda_link7': cyl(0.045, 0.08, (0, 0, 0.06)),
  'panda_link8': '',
  'panda_hand': box((0.06, 0.2, 0.05), (0, 0, 0.03)),
  'panda_leftfinger': box((0.02, 0.02, 0.05), (0, 0.01, 0.025)),
  'panda_rightfinger': box((0.02, 0.02, 0.05), (0, -0.01, 0.025)),
  'panda_hand_tcp': '',
}
# name, parent, child, xyz, rpy, lower, upper, velocity (published)
joints = [
  ('panda_joint1', 'panda_link0', 'panda_link1', (0, 0, 0.333), (0, 0, 0), -2.8973, 2.8973, 2.175),
  ('panda_joint2', 'panda_link1', 'panda_link2', (0, 0, 0), (-H, 0, 0), -1.7628, 1.7628, 2.175),
  ('panda_joint3', 'panda_link2', 'panda_link3', (0, -0.316, 0), (H, 0, 0), -2.8973, 2.8973, 2.175),
  ('panda_joint4', 'panda_link3', 'panda_link4', (0.0825, 0, 0), (H, 0, 0), -3.0718, -0.0698, 2.175),
  ('panda_joint5', 'panda_link4', 'panda_link5', (-0.0825, 0.384, 0), (-H, 0, 0), -2.8973, 2.8973, 2.61),
  ('panda_joint6', 'panda_link5', 'panda_link6', (0, 0, 0), (H, 0, 0), -0.0175, 3.7525, 2.61),
  ('panda_joint7', 'panda_link6', 'panda_link7', (0.088, 0, 0), (H, 0, 0), -2.8973, 2.8973, 2.61),
]
xml = ['<?xml version="1.0"?>', '<robot name="panda">']
for name, body in links.items():
    xml.append('  <link name="%s">%s</link>' % (name, body))
for name, parent, child, xyz, rpy, lo, up, vel in joints:
    xml.append('  <joint name="%s" type="revolute"><parent link="%s"/><child link="%s"/>'
               '<origin xyz="%g %g %g" rpy="%g %g %g"/><axis xyz="0 0 1"/>'
               '<limit lower="%g" upper="%g" effort="87" velocity="%g"/></joint>'
               % (name, parent, child, *xyz, *rpy, lo, up, vel))
fixed = [('panda_joint8', 'panda_link7', 'panda_link8', (0, 0, 0.107), (0, 0, 0)),
         ('panda_hand_joint', 'panda_link8', 'panda_hand', (0, 0, 0), (0, 0, -math.pi / 4)),
         ('panda_hand_tcp_joint', 'panda_hand', 'panda_hand_tcp', (0, 0, 0.1034), (0, 0, 0))]
for name, parent, child, xyz, rpy in fixed:
    xml.append('  <joint name="%s" type="fixed"><parent link="%s"/><child link="%s"/>'
               '<origin xyz="%g %g %g" rpy="%g %g %g"/></joint>' % (name, parent, child, *xyz, *rpy))
for name, child, axis, mimic in [('panda_finger_joint1', 'panda_leftfinger', '0 1 0', ''),
                                 ('panda_finger_joint2', 'panda_rightfinger', '0 -1 0',
                                  '<mimic joint="panda_finger_joint1"/>')]:
    xml.append('  <joint name="%s" type="prismatic"><parent link="panda_hand"/><child link="%s"/>'
               '<origin xyz="0 0 0.0584" rpy="0 0 0"/><axis xyz="%s"/>'
               '<limit lower="0" upper="0.04" effort="100" velocity="0.2"/>%s</joint>'
               % (name, child, axis, mimic))
xml.append('</robot>')
urdf = '\n'.join(xml) + '\n'
s = math.sqrt(0.5)
home = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
def robot(name, x, yaw_quat):
    return {"name": name, "urdf": urdf, "base_link": "panda_link0", "tip_link": "panda_hand_tcp",
            # The fingers open along the hand's y; the grasp frame wants them along x.
            "tcp_offset": {"position": {"x": 0, "y": 0, "z": 0},
                           "orientation": {"x": 0, "y": 0, "z": s, "w": s}},
            "base_pose": {"position": {"x": x, "y": 0.0, "z": 0.0}, "orientation": yaw_quat},
            "home": home, "control_period_s": 0.001, "acceleration_limit": 2.0}
cyl_shape = {"type": "cylinder", "radius": 0.03, "height": 0.12}
def obj(i, x, y):
    return {"id": i, "shape": cyl_shape, "pose": {"position": {"x": x, "y": y, "z": 0.06}}}
req = {
  "cell": {"robots": [robot("left", 0.0, {"x": 0, "y": 0, "z": 0.0, "w": 1.0}),
                      robot("right", 1.1, {"x": 0, "y": 0, "z": 1.0, "w": 0.0})],
           "fixed": [{"id": "bench", "movable": False, "shape": {"type": "box", "size": [0.6, 1.0, 0.04]},
                      "pose": {"position": {"x": 0.55, "y": 0.0, "z": -0.02}}}]},
  "objects": [obj("A", 0.45, 0.1), obj("B", 0.65, -0.1), obj("blocker", 0.55, 0.1)],
  "targets": [{"object": "A", "robot": "left"}, {"object": "B"}],
  "options": {"seed": 5, "disposal": {
      "left": {"position": {"x": 0.1, "y": 0.55, "z": 0.3}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}},
      "right": {"position": {"x": 1.0, "y": -0.55, "z": 0.3}, "orientation": {"x": 1, "y": 0, "z": 0, "w": 0}}}},
}
print(json.dumps(req, indent=2))
