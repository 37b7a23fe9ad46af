# owned by the io work
