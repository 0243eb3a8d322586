# programs are added as they appear
