aeroel_test(store_test unit store_test.cc LIBS aeroel_db)
