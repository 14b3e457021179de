use std::weldin;
use nothing::here;

problem x: welding { }
