# Writes examples/tray.json (python3 examples/tray.py > examples/tray.json): three
# parts on the built-in cell, two of them behind blockers, delivered to a
# tray of four slots whose first is taken by a part already there.
import json
cyl = {"type": "cylinder", "radius": 0.03, "height": 0.12}
def obj(i, x, y, z=0.06):
    return {"id": i, "shape": cyl, "pose": {"position": {"x": x, "y": y, "z": z}}}
slots = [{"position": {"x": 0.72, "y": y, "z": 0.072}} for y in (-0.2, 0.0, 0.2, 0.4)]
req = {
  "cell": "dual_ur5",
  "objects": [
    obj("P1", 0.45, -0.12), obj("P2", 0.45, 0.0), obj("P3", 0.45, 0.12),
    obj("B1", 0.38, -0.05), obj("B2", 0.38, 0.07), obj("B3", 0.53, 0.06),
    # A part already in the tray's first slot: that slot is taken.
    obj("done", 0.72, -0.2, 0.072),
    {"id": "tray", "movable": False, "shape": {"type": "box", "size": [0.14, 0.84, 0.012]},
     "pose": {"position": {"x": 0.72, "y": 0.1, "z": 0.006}}},
  ],
  "targets": [{"object": "P1", "place": slots}, {"object": "P2", "place": slots},
              {"object": "P3", "place": slots}],
  "options": {"seed": 3, "time_limit_s": 30},
}
print(json.dumps(req, indent=2))
