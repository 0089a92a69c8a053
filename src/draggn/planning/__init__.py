"""Planning: grounded goals to plans and policies, and closed-loop execution."""
