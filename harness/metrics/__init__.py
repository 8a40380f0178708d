"""What a run scored: infraction criteria over the episode log, the leaderboard's scoring, and the statistics (intervals, paired tests) that turn route runs into conclusions."""
