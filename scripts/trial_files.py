"""Where `hdrl experiment` keeps each trial's files: DIR/trials/VARIANT/ALGO/ENV/seed-S/NAME. The
one place the scripts that read trials learn that layout."""


def trial_files(directory, name):
    """(variant, algo, env, seed directory name, path) of every trial file NAME under
    DIRECTORY/trials, in sorted order."""
    for path in sorted((directory / "trials").glob(f"*/*/*/seed-*/{name}")):
        variant, algo, env, seed = path.parts[-5:-1]
        yield variant, algo, env, seed, path
