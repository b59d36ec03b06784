# the lean GPU benchmark binary (being written)
