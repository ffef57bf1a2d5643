"""The example plug-in's law (examples/controllers/pure_pursuit) in Python, operation for
operation, so that its runs can be compared with the plug-in's byte for byte."""
import math


def _clamp(v, lo, hi):
    return lo if v < lo else hi if hi < v else v


def _contact_time(px, py, wx, wy, r):
    c = (px * px + py * py) - r * r
    if c <= 0.0:
        return 0.0
    a = wx * wx + wy * wy
    b = px * wx + py * wy
    disc = b * b - a * c
    if b >= 0.0 or a == 0.0 or disc < 0.0:
        return math.inf
    return (-b - math.sqrt(disc)) / a


class PurePursuit:
    diagnostics = ("ttc", "braking")
    lookahead, cruise_speed, slow_radius, speed_gain, steer_gain, ttc_brake, margin = 1.0, 1.0, 1.0, 2.0, 5.0, 1.5, 0.1

    def time_to_collision(self, obs):
        x, y, theta, v, _ = obs["state"]
        robot = obs["robot"]
        hx, hy = math.cos(theta), math.sin(theta)
        k = robot["body_length"] / 2 - robot["body_rear_overhang"]
        cx, cy = x + k * hx, y + k * hy
        radius = 0.5 * math.hypot(robot["body_length"], robot["body_width"])
        vx, vy = v * hx, v * hy
        least = math.inf
        for ob in obs["obstacles"]:
            fp = ob["footprint"]
            bounding = float(fp["radius"]) if fp["kind"] == 0 else math.hypot(*map(float, fp["half_extents"]))
            r = radius + bounding + self.margin
            least = min(least, _contact_time(float(ob["centre"][0]) - cx, float(ob["centre"][1]) - cy,
                                             float(ob["velocity"][0]) - vx, float(ob["velocity"][1]) - vy, r))
        return least

    def __call__(self, obs):
        x, y, theta, v, phi = map(float, obs["state"])
        gx, gy, tolerance = map(float, obs["goal"])
        lim = obs["limits"]
        dx, dy = gx - x, gy - y
        distance = math.hypot(dx, dy)
        alpha = math.remainder(math.atan2(dy, dx) - theta, 2.0 * math.pi)
        reach = max(distance, self.lookahead)
        phi_target = _clamp(math.atan(2.0 * obs["robot"]["wheelbase"] * math.sin(alpha) / reach),
                            -lim["max_steer"], lim["max_steer"])
        ttc = self.time_to_collision(obs)
        braking = ttc < self.ttc_brake
        v_target = 0.0 if distance < tolerance else self.cruise_speed * min(1.0, distance / self.slow_radius)
        if braking:
            v_target = 0.0
        a = _clamp(self.speed_gain * (v_target - v), -lim["max_accel"], lim["max_accel"])
        omega = _clamp(self.steer_gain * (phi_target - phi), -lim["max_steer_rate"], lim["max_steer_rate"])
        return a, omega, {"ttc": ttc, "braking": 1.0 if braking else 0.0}
