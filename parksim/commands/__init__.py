"""The subcommands beyond run/decide/keys, one module each; ``parksim.cli`` assembles them."""
