#!/usr/bin/env python3
"""The plant example: what an optimiser of a powder process asks Repose, with the generated
client (repose_client.py beside this file, standard library only).

1. Take the model answering now and pin every later prediction to its version, so the whole
   search sees one model even while refits land.
2. Find the drum speed that gives the target dynamic angle of repose for the plant's powder
   (GET /v1/predict/rpm).
3. Evaluate a batch of candidates around it, other frictions (formulations) at speeds near that
   one (POST /v1/predict), and report the candidate closest to the target.

Usage: python3 examples/plant_optimiser.py [--url http://127.0.0.1:8080] [--target-aor 40]
                                           [--mu-s 0.8] [--mu-r 0.35] [--preset paper]
                                           [--diameter 0.5]
--diameter is the plant drum's diameter in m (sent as drum_diameter_m; default the preset's
drum); at another drum than the model's the last line says what the prediction rests on (the
answer's scale_up: Froude similarity, the model drum's speed with the same Fr; docs/scale-up.md). An unreachable server or an error answer prints one line and exits 1.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from repose_client import DEFAULT_URL, ApiError, Client  # noqa: E402


def candidates(mu_s, mu_r, rpm, diameter=None):
    """Frictions 0.1 (mu_s) and 0.05 (mu_r) either side of the powder's, at 0.8, 1 and 1.2 times
    the speed found, within the service's ranges."""
    out = []
    for s in (mu_s - 0.1, mu_s, mu_s + 0.1):
        for r in (mu_r - 0.05, mu_r, mu_r + 0.05):
            for factor in (0.8, 1.0, 1.2):
                if 0 <= s <= 2 and 0 <= r <= 2:
                    point = {"mu_s": round(s, 4), "mu_r": round(r, 4),
                             "rpm": round(rpm * factor, 6)}
                    if diameter is not None:
                        point["drum_diameter_m"] = diameter
                    out.append(point)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--url", default=DEFAULT_URL)
    parser.add_argument("--target-aor", type=float, default=40.0, help="deg")
    parser.add_argument("--mu-s", type=float, default=0.8, help="the powder's sliding friction")
    parser.add_argument("--mu-r", type=float, default=0.35, help="the powder's rolling friction")
    parser.add_argument("--preset", default="paper", help="the fidelity whose model answers")
    parser.add_argument("--diameter", type=float, default=None,
                        help="the plant drum's diameter, m (default: the preset's drum)")
    args = parser.parse_args()
    client = Client(args.url)

    model = client.get_model(preset=args.preset)
    version = model["version"]
    print(f"model version {version} ({model['form']['name']}, preset {model['preset']})")

    speed = client.get_predict_rpm(args.mu_s, args.mu_r, args.target_aor, preset=args.preset,
                                   model_version=version, drum_diameter_m=args.diameter)
    if not speed["reachable"]:
        low, high = speed["aor_range_deg"]
        print(f"target {args.target_aor} deg is not reachable: {speed['message']} "
              f"(reachable {low}..{high} deg)")
        return 1
    rpm = speed["rpm"]
    print(f"target {args.target_aor:.4f} deg at mu_s {args.mu_s:.4f} mu_r {args.mu_r:.4f}: "
          f"rpm {rpm:.6f} (Fr {speed['froude']:.6f}, drum {speed['drum_diameter_m']} m, "
          f"extrapolation {str(speed['extrapolation']).lower()})")

    points = candidates(args.mu_s, args.mu_r, rpm, args.diameter)
    batch = client.post_predict({"preset": args.preset, "model_version": version,
                                 "points": points})
    assert batch["model_version"] == version
    print(f"{len(points)} candidates (model version {batch['model_version']}):")
    predicted = []
    for p, answer in zip(points, batch["predictions"]):
        if "error" in answer:  # a point the model cannot answer carries its own error
            print(f"  mu_s {p['mu_s']:.4f} mu_r {p['mu_r']:.4f} rpm {p['rpm']:.6f}: "
                  f"no prediction ({answer['error']['code']}: {answer['error']['message']})")
            continue
        low, high = answer["pi95_deg"]
        print(f"  mu_s {p['mu_s']:.4f} mu_r {p['mu_r']:.4f} rpm {p['rpm']:.6f}: "
              f"AoR {answer['aor_deg']:.6f} deg (95% PI {low:.3f}..{high:.3f})")
        predicted.append((p, answer))
    if not predicted:
        print("no candidate could be predicted")
        return 1
    best, answer = min(predicted, key=lambda pa: abs(pa[1]["aor_deg"] - args.target_aor))
    print(f"closest to {args.target_aor:.4f} deg: mu_s {best['mu_s']:.4f} mu_r {best['mu_r']:.4f} "
          f"rpm {best['rpm']:.6f}, AoR {answer['aor_deg']:.6f} deg")
    scale = answer.get("scale_up")
    if scale:  # another drum than the model's: say what the prediction rests on
        print(f"scale-up: Froude similarity, as {scale['model_drum_rpm']:.4f} rpm in the model's "
              f"{scale['model_drum_diameter_m']} m drum (D x {scale['diameter_ratio']:.3g}); "
              f"{scale['warning'] or 'nothing extrapolated'}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except ApiError as e:
        sys.exit(f"plant_optimiser: {e}")
