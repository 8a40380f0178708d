"""Time FutureX training steps and planning latency on this CPU (prints, asserts nothing).

    python benchmarks/bench_futurex.py [--batch 64] [--train-threads 2] [--steps 8] [--calls 200]
                                       [--token-dim 128] [--bev-size 128]

Training: one Adam step of the full FutureX loss (thinking forward + backward, plus K no-grad
encoder passes for the latent targets, as the trainer does), and of the ltf baseline.
Inference: batch 1, one thread, under torch.inference_mode: instant, thinking, and auto with
the switch forced low (W and S skipped) and high (W and S run). Medians over --calls calls.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import platform
import statistics
import time

import torch

from policies.futurex.losses import futurex_loss, ltf_loss
from policies.futurex.model import FutureX, FutureXConfig, parameter_breakdown


def _inputs(cfg: FutureXConfig, b: int) -> tuple[torch.Tensor, ...]:
    g = torch.Generator().manual_seed(0)
    bev = (torch.rand(b, cfg.bev_channels, cfg.bev_size, cfg.bev_size, generator=g) > 0.9).to(torch.uint8) * 255
    return bev, torch.rand(b, generator=g) * 10.0, torch.randn(b, 2, generator=g) * 20.0, torch.randint(0, 4, (b,))


def train_rate(model: FutureX, batch: int, steps: int) -> tuple[float, float]:
    """(samples per wall second, samples per CPU second of this process) of full training steps.

    The CPU-time rate at one thread is what an idle core would do, even on a busy machine."""
    cfg = model.cfg
    model.train()
    opt = torch.optim.Adam(model.parameters(), lr=1e-4)
    x = _inputs(cfg, batch)
    w_gt = torch.randn(batch, cfg.horizon, 3)  # [B, T, 3]

    def step() -> None:
        if cfg.world_model:
            with torch.no_grad():
                targets = [model.encode(*x) for _ in range(cfg.segments)]  # K × [B, L, C]
            loss, _ = futurex_loss(model(*x, mode="thinking"), w_gt, targets)
        else:
            loss, _ = ltf_loss(model(*x, mode="instant"), w_gt)
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()

    step()
    times, cpu = [], []
    for _ in range(steps):
        t0, c0 = time.perf_counter(), time.process_time()
        step()
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return batch / statistics.median(times), batch / statistics.median(cpu)


def latency_ms(model: FutureX, mode: str, calls: int) -> tuple[float, float]:
    """Median (wall, CPU) time of one batch-1 forward pass [ms]."""
    model.eval()
    x = _inputs(model.cfg, 1)
    times, cpu = [], []
    with torch.inference_mode():
        for i in range(calls + 10):
            t0, c0 = time.perf_counter(), time.process_time()
            model(*x, mode=mode)
            if i >= 10:
                times.append(time.perf_counter() - t0)
                cpu.append(time.process_time() - c0)
    return 1e3 * statistics.median(times), 1e3 * statistics.median(cpu)


def _force_switch(model: FutureX, logit: float) -> None:
    assert model.switch is not None
    last = model.switch.mlp[-1]
    assert isinstance(last, torch.nn.Linear)
    with torch.no_grad():
        last.weight.zero_()
        last.bias.fill_(logit)


def _report_train(model: FutureX, args: argparse.Namespace) -> None:
    torch.set_num_threads(args.train_threads)
    wall, _ = train_rate(model, args.batch, args.steps)
    torch.set_num_threads(1)
    wall1, cpu1 = train_rate(model, args.batch, args.steps)
    print(f"  train  batch {args.batch}: {wall:7.1f} samples/s wall on {args.train_threads} threads; "
          f"1 thread: {wall1:6.1f} wall, {cpu1:6.1f} per CPU-second")


def _report_plan(model: FutureX, label: str, mode: str, calls: int) -> None:
    torch.set_num_threads(1)
    wall, cpu = latency_ms(model, mode, calls)
    print(f"  plan   {label:<15} batch 1, 1 thread: {wall:6.2f} ms wall, {cpu:6.2f} ms CPU")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--batch", type=int, default=64)
    ap.add_argument("--train-threads", type=int, default=2)
    ap.add_argument("--steps", type=int, default=8, help="timed training steps per model")
    ap.add_argument("--calls", type=int, default=200, help="timed inference calls per mode")
    ap.add_argument("--token-dim", type=int, default=FutureXConfig.token_dim)
    ap.add_argument("--bev-size", type=int, default=FutureXConfig.bev_size)
    args = ap.parse_args()

    print(f"torch {torch.__version__}, {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.2f}")
    for k in (2, 4):
        cfg = FutureXConfig(token_dim=args.token_dim, bev_size=args.bev_size, segments=k)
        torch.manual_seed(0)
        model = FutureX(cfg)
        print(f"\nFutureX K={k}: parameters {parameter_breakdown(model)}")
        _report_train(model, args)
        for mode in ("instant", "thinking"):
            _report_plan(model, mode, mode, args.calls)
        for label, logit in (("auto (d low)", -10.0), ("auto (d high)", 10.0)):
            _force_switch(model, logit)
            _report_plan(model, label, "auto", args.calls)
    cfg = dataclasses.replace(FutureXConfig(token_dim=args.token_dim, bev_size=args.bev_size), world_model=False)
    torch.manual_seed(0)
    ltf = FutureX(cfg)
    print(f"\nltf: parameters {parameter_breakdown(ltf)}")
    _report_train(ltf, args)
    _report_plan(ltf, "instant", "instant", args.calls)


if __name__ == "__main__":
    main()
