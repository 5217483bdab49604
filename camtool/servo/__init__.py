"""The NC feed drive that cuts the cam: servo models, errors and matching (book chapter 6)."""
