# Plans and verifies the inline cell examples with robot descriptions as
# their makers publish them: a checkout of franka_description (its generated
# robots/panda_arm_hand.urdf and meshes/collision/*.stl) and of
# Universal_Robots_ROS2_Description (urdf/ur5.urdf, generated from its xacro,
# and meshes/ur5/collision/*.obj). The URDF text goes in unedited; what a
# request adds is the cell's business: the mesh bytes, the TCP (tcp_offset),
# the base pose, and for the UR5 a hand of its own. Nothing here is shipped:
# the descriptions are the user's.
#   python3 examples/published_robots.py --panda DIR --ur5 DIR [--reachgraph PATH]
import argparse, base64, json, math, os, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))


def meshes(directory, names, prefix, fmt):
    out = {}
    for name in names:
        with open(os.path.join(directory, name + '.' + fmt), 'rb') as f:
            out[prefix + name + '.' + fmt] = {'format': fmt,
                                              'data_base64': base64.b64encode(f.read()).decode()}
    return out


def panda_request(root):
    request = json.load(open(os.path.join(here, 'panda_cell.json')))
    urdf = open(os.path.join(root, 'robots', 'panda_arm_hand.urdf')).read()
    mesh = meshes(os.path.join(root, 'meshes', 'collision'),
                  ['hand', 'finger'] + ['link%d' % i for i in range(8)],
                  'package://franka_panda_description/meshes/collision/', 'stl')
    s = math.sqrt(0.5)
    for robot in request['cell']['robots']:
        robot.update(urdf=urdf, tip_link='panda_hand', meshes=mesh,
                     # The hand's TCP, 10.34 cm out; its fingers close along y: turned to x.
                     tcp_offset={'position': {'x': 0, 'y': 0, 'z': 0.1034},
                                 'orientation': {'x': 0, 'y': 0, 'z': s, 'w': s}})
    return request


def ur5_request(root):
    request = json.load(open(os.path.join(here, 'inline_cell.json')))
    urdf = open(os.path.join(root, 'urdf', 'ur5.urdf')).read()
    mesh = meshes(os.path.join(root, 'meshes', 'ur5', 'collision'),
                  ['base', 'shoulder', 'upperarm', 'forearm', 'wrist1', 'wrist2', 'wrist3'],
                  'package://ur_description/meshes/ur5/collision/', 'obj')

    def box(size, xyz):
        return {'shape': {'type': 'box', 'size': size}, 'pose': {'position': dict(zip('xyz', xyz))}}
    # inline_cell.json's gripper (URDF links there), as hand shapes in the TCP frame.
    hand = [box([0.12, 0.06, 0.06], [0, 0, -0.07]), box([0.015, 0.03, 0.06], [0.05, 0, -0.01]),
            box([0.015, 0.03, 0.06], [-0.05, 0, -0.01])]
    # base_link is REP-103 (x forward), turned by pi from the UR's own base frame.
    turns = [{'x': 0, 'y': 0, 'z': 1.0, 'w': 0.0}, {'x': 0, 'y': 0, 'z': 0.0, 'w': 1.0}]
    for robot, turn in zip(request['cell']['robots'], turns):
        robot.update(urdf=urdf, base_link='base_link', tip_link='tool0', hand=hand, meshes=mesh,
                     tcp_offset={'position': {'x': 0, 'y': 0, 'z': 0.1}})
        robot['base_pose']['orientation'] = turn
    return request


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--panda', help='a franka_description checkout')
    parser.add_argument('--ur5', help='a Universal_Robots_ROS2_Description checkout')
    parser.add_argument('--reachgraph', default=os.path.join(here, '..', 'build', 'cli', 'reachgraph'))
    args = parser.parse_args()
    failed = False
    with tempfile.TemporaryDirectory() as work:
        for name, root, make in [('panda', args.panda, panda_request), ('ur5', args.ur5, ur5_request)]:
            if not root:
                continue
            request_file = os.path.join(work, name + '.json')
            result_file = os.path.join(work, name + '.result.json')
            json.dump(make(root), open(request_file, 'w'))
            with open(result_file, 'w') as out:
                planned = subprocess.run([args.reachgraph, 'plan', request_file], stdout=out,
                                         stderr=subprocess.PIPE, text=True)
            if planned.returncode != 0:
                print(f'{name}: plan failed ({planned.returncode}): {planned.stderr.strip()}')
                failed = True
                continue
            result = json.load(open(result_file))
            verified = subprocess.run([args.reachgraph, 'verify', request_file, result_file],
                                      capture_output=True, text=True)
            print(f"{name}: solved {result['solved']}, {len(result['sequence'])} steps, "
                  f"{result['stats']['total_time_s']:.3f} s, robots {json.dumps(result['robots'])}; "
                  f"verify: {verified.stdout.strip()}")
            failed = failed or not result['solved'] or verified.returncode != 0
    sys.exit(1 if failed else 0)


if __name__ == '__main__':
    main()
