# intervote::cgal — exact polygon restrictions and regions (CGAL Polygon_set_2 on Epeck).
