"""What the demo scenario generators (make_demo.py, make_landing_demo.py)
share: timed change lines, and a UAV's pose report that visits a live
destination or flies on."""
import json
import math


class Scenario:
    def __init__(self, rng):
        self.rng = rng
        self.lines = []

    def emit(self, t, method, params):
        self.lines.append({"t": round(t, 1), "method": method, "params": params})

    def pose_report(self, t, uid, pose, live, p_visit):
        """With probability p_visit (when any is live) the UAV reaches a
        random live destination, which it reports visited; else it flies
        40 m on along its heading. pose: {id: [x, y, heading]}, updated."""
        visited = []
        if live and self.rng.random() < p_visit:
            v = live.pop(self.rng.randrange(len(live)))
            heading = math.atan2(v["y"] - pose[uid][1], v["x"] - pose[uid][0])
            pose[uid] = [v["x"], v["y"], heading]
            visited = [v["id"]]
        else:
            pose[uid][0] += 40 * math.cos(pose[uid][2])
            pose[uid][1] += 40 * math.sin(pose[uid][2])
        self.emit(t, "uavs.update", {"uav": {"id": uid, "x": round(pose[uid][0], 1),
                                             "y": round(pose[uid][1], 1),
                                             "heading": round(pose[uid][2], 4)},
                                     "visited": visited})

    def print(self):
        for line in self.lines:
            print(json.dumps(line, separators=(",", ":")))
