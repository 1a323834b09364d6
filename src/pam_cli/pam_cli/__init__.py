"""pam: the command line of the PAM graph (see pam_cli.main)."""
