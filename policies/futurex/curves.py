"""A training run's per-epoch loss rows: the CSV and the PNG of its curves."""

from __future__ import annotations

import csv
from pathlib import Path


def write_loss_rows(path: Path, rows: list[dict[str, float]]) -> None:
    """The per-epoch rows as CSV, columns of the last row (an earlier row missing one leaves it empty)."""
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[-1]), extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)


def plot_curves(csv_path: Path, png_path: Path) -> None:
    """Training losses; validation trajectory errors [m]; and, for FutureX, the validation imagination error
    (rollout and copy-z⁰ per segment k, normalised: the mean latent scores 1). Shares, accuracies and the
    targets' variances stay in the CSV."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    df = pd.read_csv(csv_path)
    skip = ("val_switch_acc", "val_think_share", "val_g_share", "think_ratio")
    cols = [c for c in df.columns if c not in ("epoch", "minutes", "samples", *skip) and "target_var" not in c]
    panels = {"training losses": [c for c in cols if not c.startswith("val_")],
              "validation L1 / ADE / FDE [m]": [c for c in cols if c.startswith("val_") and "nerr" not in c],
              "validation imagination error (mean latent = 1)": [c for c in cols if c.startswith("val_nerr")]}
    panels = {title: names for title, names in panels.items() if names}
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 4), squeeze=False)
    for ax, (title, names) in zip(axes[0], panels.items(), strict=True):
        for c in names:
            ax.plot(df["epoch"], df[c], marker="o", label=c, linestyle="--" if "copy" in c else "-")
        ax.set_title(title)
        ax.set_xlabel("epoch")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    plt.close(fig)
