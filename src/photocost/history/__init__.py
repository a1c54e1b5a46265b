"""A firm's completed jobs: the ledger, and how its estimates scored against the actuals."""
