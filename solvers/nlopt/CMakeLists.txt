# intervote::nlopt — nonlinear restrictions (muparser expressions, interval classification, NLopt).
