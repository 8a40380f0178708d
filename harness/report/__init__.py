"""Every file a run writes and every picture of it: routes.csv, infractions.csv, summary.csv, the leaderboard JSON, plots, videos and the CI gate."""
