# a subject file with nothing in it

# still nothing
